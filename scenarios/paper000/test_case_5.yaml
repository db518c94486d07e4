name: paper000_test_case_5
description: >-
  Paper 000's kind of test sequence 5 - one user (short man, white long-sleeved shirt, no hair)
  roughly facing a Kinect v1 at 2.8 m in a cluttered office, raising a hand, turning in place to
  -90 deg and back, raising both hands, turning the torso, bending, stretching and waving for
  28 s at 30 fps (Table 1's OpenNI comparison).
fps: 30
frames: 840             # 28 s, as a Kinect v1 records
seed: 105
room: {floor: true, walls: true, clutter: true}
people:
  - preset: male_p05
    look: {shirt_rgb: [0.92, 0.92, 0.90], shirt_pattern: plain, sleeves: long, hair: none}
    start: {x_m: -0.5, z_m: 0.0, yaw_deg: 10}
    # Natural clip lengths (duration_s only cuts turn_in_place at -90 deg and back at 0): 29.2 s.
    motion:
      - {clip: raise_hand, side: right, hold_s: 0.8}               # 3.2 s
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 3.1}  # whole body to -90 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 2.6}   # and back to 0
      - {clip: raise_both_hands, hold_s: 0.8}                      # 3.2 s
      - {clip: turn_torso, angle_deg: 60, hold_s: 0.3}             # 6.5 s, +-60 deg
      - {clip: bend_forward, angle_deg: 25, hold_s: 0.3}           # 4.3 s
      - {clip: stretch, hold_s: 0.5}                               # 3.5 s
      - {clip: wave, side: left, hold_s: 0.8}                      # 2.8 s
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.5, 0, -0.9], yaw_deg: 40}
  - {kind: cupboard, position_m: [-1.8, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.8]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
