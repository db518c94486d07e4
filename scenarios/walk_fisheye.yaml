name: walk_fisheye
description: A person walks a line past a robot with a fish-eye camera on a tilting head (paper 003).
fps: 15
frames: 45
seed: 2
people:
  - preset: female_p50
    start: {x_m: -1.5, z_m: 0.5, yaw_deg: 90}
    motion:
      - {clip: walk_line, speed_mps: 1.0}
props:
  - {kind: chessboard, position_m: [0.0, 0.0, -1.5]}
cameras:
  - name: fisheye
    model: fisheye
    width_px: 640
    height_px: 480
    fov_deg: 185
    rig: tilting_head
    robot_xz_m: [0.0, 2.5]
    robot_yaw_deg: 180
    height_m: 1.3
    tilt_deg: [0, 20]
    tilt_hold_s: 1.5
