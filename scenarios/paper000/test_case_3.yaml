name: paper000_test_case_3
description: Paper 000's kind of test sequence 3 - one user roughly facing a Kinect v1 at 3.2 m in an office, raising hands, rotating, bending and stretching for 28 s (Table 1's OpenNI comparison).
fps: 15
frames: 420
seed: 103
people:
  - preset: male_p95
    start: {x_m: 0.4, z_m: 0.0, yaw_deg: -20}
    motion:
      - {clip: stand, duration_s: 3}
      - {clip: turn_torso, duration_s: 5, angle_deg: 55}
      - {clip: raise_hand, duration_s: 4, side: left}
      - {clip: bend_forward, duration_s: 4, angle_deg: 25}
      - {clip: raise_both_hands, duration_s: 4}
      - {clip: turn_torso, duration_s: 4, angle_deg: 35}
      - {clip: wave, duration_s: 4, side: right}
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 3.2]
    look_at_m: [0.0, 1.0, 0.0]
    detectors: [kinect_skeleton]
