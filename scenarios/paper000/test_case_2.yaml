name: paper000_test_case_2
description: Paper 000's kind of test sequence 2 - one user roughly facing a Kinect v1 at 2.0 m in an office, raising hands, rotating, bending and stretching for 28 s (Table 1's OpenNI comparison).
fps: 15
frames: 420
seed: 102
people:
  - preset: female_p50
    start: {x_m: -0.3, z_m: 0.0, yaw_deg: 15}
    motion:
      - {clip: raise_both_hands, duration_s: 4}
      - {clip: point_sideways, duration_s: 4, side: left}
      - {clip: turn_torso, duration_s: 5, angle_deg: 50}
      - {clip: stretch, duration_s: 5}
      - {clip: wave, duration_s: 5, side: left}
      - {clip: bend_forward, duration_s: 5, angle_deg: 40}
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.0]
    look_at_m: [0.0, 1.0, 0.0]
    detectors: [kinect_skeleton]
