name: paper002_head_turning_low_light
description: >-
  Paper 002's head-pose evaluation in low light (its Fig. 8) - one user standing 1.5 m in front
  of a Kinect v1 turns his head in predefined directions from 0 to +180 deg and back, then to
  -180 deg, in 10 deg steps held 0.5 s each (7 to 8 frames at 15 fps); ambient and directional
  light at 0.35 of the normal. Ground truth head yaw per frame.
fps: 15
frames: 419              # 27.9 s: 2 s still, then the 25.9 s head_turn to its end
seed: 212
light:
  # 0.35 of the default light (ambient 0.38, directional [0.72, 0.72, 0.68]), from the first
  # frame (and in the empty-scene frames) on.
  ambient_rgb: [0.133, 0.133, 0.133]
  directional_rgb: [0.252, 0.252, 0.238]
people:
  # Skin type IV.
  - preset: male_p05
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
