name: paper002_head_turning_normal
description: >-
  Paper 002's head-pose evaluation - one user standing 1.5 m in front of a Kinect v1 turns her
  head in predefined directions from 0 to +180 deg and back, then to -180 deg, in 10 deg steps
  held 0.5 s each (7 to 8 frames at 15 fps), in normal room light. Ground truth head yaw per
  frame; the paper's success rate falls with the angle and stays above 50 % up to 120 deg.
fps: 15
frames: 419              # 27.9 s: 2 s still, then the 25.9 s head_turn to its end
seed: 211
people:
  # Skin type III.
  - preset: female_p95
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 2}
      - {clip: head_turn, hold_s: 0.5}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 1.5]
    look_at_m: [0.0, 1.45, 0.0]
    background_frames: 30     # the empty room, for the skin tracker's background model
