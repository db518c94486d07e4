name: paper000_test_case_5
description: Paper 000's kind of test sequence 5 - one user roughly facing a Kinect v1 at 2.8 m in an office, raising hands, rotating, bending and stretching for 28 s (Table 1's OpenNI comparison).
fps: 15
frames: 420
seed: 105
people:
  - preset: male_p05
    start: {x_m: -0.5, z_m: 0.0, yaw_deg: -10}
    motion:
      - {clip: raise_hand, duration_s: 4, side: right}
      - {clip: turn_torso, duration_s: 6, angle_deg: 60}
      - {clip: raise_both_hands, duration_s: 4}
      - {clip: stretch, duration_s: 5}
      - {clip: turn_torso, duration_s: 5, angle_deg: 30}
      - {clip: wave, duration_s: 4, side: left}
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.8]
    look_at_m: [0.0, 1.0, 0.0]
    detectors: [kinect_skeleton]
