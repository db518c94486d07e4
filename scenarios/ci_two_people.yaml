name: ci_two_people
description: Two people before a Kinect v1 at 3 m, one waving, one walking across behind them (papers 000, 002 - several users).
fps: 15
frames: 45
seed: 3
people:
  - preset: male_p50
    start: {x_m: -0.5, z_m: 0.3, yaw_deg: 10}
    motion:
      - {clip: wave, side: right, duration_s: 3}
  - preset: female_p50
    start: {x_m: 1.4, z_m: -0.9, yaw_deg: -90}
    motion:
      - {clip: walk_line, speed_mps: 1.1, duration_s: 3}
props:
  - {kind: table, position_m: [-1.6, 0, -1.2], yaw_deg: 10}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 3.0]
    look_at_m: [0.0, 1.0, 0.0]
    # The simulated detectors, registering everyone at once (CI holds their figures, not
    # NiTE's random registration delays: the defaults are for paper 000's 28 s sequences).
    detectors:
      - {name: kinect_skeleton, acquisition_s: 0.5, registration_success_probability: 1, unregistrable_probability: 0}
      - openpose_body25
