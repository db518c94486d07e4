name: ci_four_people
description: Four people in a bar-like room before a Kinect v1 at 3.5 m; one walks across and passes behind two others (paper 002 - up to four people).
fps: 15
frames: 45
seed: 4
people:
  - preset: male_p50
    start: {x_m: -1.3, z_m: 0.0, yaw_deg: 20}
    motion:
      - {clip: raise_hand, side: left, duration_s: 3}
  - preset: female_p50
    start: {x_m: -0.3, z_m: 0.4, yaw_deg: -15}
    motion:
      - {clip: turn_torso, duration_s: 3}
  - preset: male_p95
    start: {x_m: 0.8, z_m: 0.2, yaw_deg: 0}
    motion:
      - {clip: wave, side: right, duration_s: 3}
  - preset: female_p05
    start: {x_m: 1.6, z_m: -1.0, yaw_deg: -90}
    motion:
      - {clip: walk_line, speed_mps: 1.2, duration_s: 3}
props:
  - {kind: table, position_m: [0.2, 0, -2.2], yaw_deg: 0}
  - {kind: bottle, position_m: [0.2, 0.75, -2.2], color_rgb: [0.2, 0.5, 0.1]}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.3, 3.5]
    look_at_m: [0.0, 1.0, 0.0]
    # The simulated detectors, registering everyone at once (CI holds their figures, not
    # NiTE's random registration delays: the defaults are for paper 000's 28 s sequences).
    detectors:
      - {name: kinect_skeleton, acquisition_s: 0.5, registration_success_probability: 1, unregistrable_probability: 0}
      - openpose_body25
