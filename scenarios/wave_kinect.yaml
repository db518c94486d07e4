name: wave_kinect
description: A person raises a hand and waves in front of a Kinect v1 at 2.5 m (papers 000, 002).
fps: 15
frames: 45
seed: 1
light:
  direction_to_light: [0.4, 1.0, 0.6]
  changes:
    - {time_s: 2.0, ramp_s: 0.5, ambient_scale: 0.7, directional_scale: 0.6}
people:
  - preset: default
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: raise_hand, side: right, duration_s: 1.5}
      - {clip: wave, side: right, duration_s: 1.5}
props:
  - {kind: table, position_m: [1.2, 0, -0.6], yaw_deg: 20}
  - {kind: bottle, position_m: [1.2, 0.75, -0.6], color_rgb: [0.8, 0.1, 0.1]}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.5]
    look_at_m: [0.0, 1.0, 0.0]
