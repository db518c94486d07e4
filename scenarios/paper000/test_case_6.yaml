name: paper000_test_case_6
description: >-
  Paper 000's kind of test sequence 6 - one user (tall, broad woman, blue and white checked
  short-sleeved shirt, long hair) roughly facing a Kinect v1 at 2.4 m in a cluttered office,
  bending, raising both hands, turning in place to -90 deg and back, pointing sideways, turning
  the torso and stretching for 28 s at 30 fps (Table 1's OpenNI comparison).
fps: 30
frames: 840             # 28 s, as a Kinect v1 records
seed: 106
room: {floor: true, walls: true, clutter: true}
people:
  - preset: female_p95
    look: {shirt_rgb: [0.25, 0.30, 0.65], shirt_rgb2: [0.90, 0.90, 0.90], shirt_pattern: checks, sleeves: short, hair: long, hair_rgb: [0.30, 0.18, 0.08]}
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 5}
    # Natural clip lengths (duration_s only cuts turn_in_place at -90 deg and back at 0): 29.1 s.
    motion:
      - {clip: bend_forward, angle_deg: 45}                        # 5.0 s
      - {clip: raise_both_hands}                                   # 4.0 s
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 3.1}  # whole body to -90 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 2.6}   # and back to 0
      - {clip: point_sideways, side: left}                         # 4.0 s
      - {clip: turn_torso, angle_deg: 50, hold_s: 0.5}             # 6.9 s, +-50 deg
      - {clip: stretch, hold_s: 0.5}                               # 3.5 s
props:
  # The table stands back from her left hand: at (1.4, 0, -0.8) her pointing arm reached it and
  # torso_pca lost her from then to the end of the sequence (DP 55 % instead of 100 %).
  - {kind: table, position_m: [1.7, 0, -1.0], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.4]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
