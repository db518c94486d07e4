name: paper000_test_case_1
description: Paper 000's kind of test sequence 1 - one user roughly facing a Kinect v1 at 2.5 m in an office, raising hands, rotating, bending and stretching for 28 s (Table 1's OpenNI comparison).
fps: 15
frames: 420
seed: 101
people:
  - preset: male_p50
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 2}
      - {clip: raise_hand, duration_s: 3, side: right}
      - {clip: wave, duration_s: 3, side: right}
      - {clip: raise_both_hands, duration_s: 4}
      - {clip: turn_torso, duration_s: 4, angle_deg: 40}
      - {clip: bend_forward, duration_s: 4, angle_deg: 30}
      - {clip: stretch, duration_s: 4}
      - {clip: turn_torso, duration_s: 4, angle_deg: 40}
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.5]
    look_at_m: [0.0, 1.0, 0.0]
    detectors: [kinect_skeleton]
