name: living_room
description: Two people in a furnished room seen by a robot-mounted Kinect; one sits down, one walks past a cupboard whose door opens (paper 001's occlusions and large objects).
fps: 15
frames: 90
seed: 6
people:
  - preset: female_p95
    start: {x_m: -0.8, z_m: -0.2, yaw_deg: 0}
    motion:
      - {clip: sit_on_chair}
  - preset: male_p95
    start: {x_m: 1.2, z_m: -1.5, yaw_deg: -90}
    motion:
      - {clip: walk_line, speed_mps: 0.8}
props:
  - {kind: chair, position_m: [-0.8, 0, -0.55], yaw_deg: 0}
  - {kind: table, position_m: [0.6, 0, 0.6], yaw_deg: 10}
  - {kind: bottle, position_m: [0.5, 0.75, 0.6], color_rgb: [0.1, 0.3, 0.8]}
  - {kind: bottle, position_m: [0.75, 0.75, 0.5], color_rgb: [0.9, 0.7, 0.1]}
  - {kind: cup, position_m: [0.35, 0.75, 0.7]}
  - {kind: cupboard, position_m: [2.2, 0, -2.4], yaw_deg: -20, door_deg: [[0, 0], [3, 90]]}
cameras:
  - name: kinect
    model: kinect_v1
    rig: robot
    robot_xz_m: [0.0, 2.8]
    robot_yaw_deg: 180
    height_m: 1.1
    pitch_deg: 8
