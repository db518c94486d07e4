name: ci_sitting
description: A person stands, then sits down on a chair in front of a robot-mounted Kinect (paper 003 posture; CI suite).
fps: 15
frames: 60
seed: 11
people:
  - preset: female_p50
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: sit_on_chair, hold_s: 2}
props:
  - {kind: chair, position_m: [0.0, 0, -0.35], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    rig: robot
    robot_xz_m: [0.3, 2.6]
    robot_yaw_deg: 180
    height_m: 1.1
    pitch_deg: 10
