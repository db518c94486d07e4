name: ci_head_turning
description: >-
  Paper 002's head-pose evaluation, short (CI) - one user 1.5 m in front of a Kinect v1 turns
  his head from 0 to +180 deg in 10 deg steps held 0.35 s each (5 frames at 15 fps); the full
  0 -> +-180 deg sequence is scenarios/paper002/head_turning_normal.yaml.
fps: 15
frames: 150              # 10 s: 0.6 s still, then the 9.35 s head_turn (side left: + only)
seed: 232
people:
  # Skin type II.
  - preset: male_p50
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 0.6}
      - {clip: head_turn, side: left, hold_s: 0.35}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 1.5]
    look_at_m: [0.0, 1.45, 0.0]
    background_frames: 30     # the empty room, for the skin tracker's background model
