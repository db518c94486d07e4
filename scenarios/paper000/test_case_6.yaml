name: paper000_test_case_6
description: Paper 000's kind of test sequence 6 - one user roughly facing a Kinect v1 at 2.3 m in an office, raising hands, rotating, bending and stretching for 28 s (Table 1's OpenNI comparison).
fps: 15
frames: 420
seed: 106
people:
  - preset: female_p95
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 5}
    motion:
      - {clip: stand, duration_s: 2}
      - {clip: bend_forward, duration_s: 5, angle_deg: 45}
      - {clip: raise_both_hands, duration_s: 5}
      - {clip: turn_torso, duration_s: 6, angle_deg: 50}
      - {clip: point_sideways, duration_s: 5, side: left}
      - {clip: stretch, duration_s: 5}
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.3]
    look_at_m: [0.0, 1.0, 0.0]
    detectors: [kinect_skeleton]
