name: paper000_test_case_3
description: >-
  Paper 000's kind of test sequence 3 - one user (tall, broad man, grey and navy striped
  short-sleeved shirt) roughly facing a Kinect v1 at 3.4 m in a cluttered office, turning in
  place to +90 deg and back, raising a hand, bending, turning in place to -90 deg and back,
  raising both hands and waving for 28 s at 30 fps (Table 1's OpenNI comparison).
fps: 30
frames: 840             # 28 s, as a Kinect v1 records
seed: 103
room: {floor: true, walls: true, clutter: true}
people:
  - preset: male_p95
    look: {shirt_rgb: [0.38, 0.38, 0.42], shirt_rgb2: [0.10, 0.15, 0.35], shirt_pattern: stripes, sleeves: short, hair: short, hair_rgb: [0.05, 0.04, 0.04]}
    start: {x_m: 0.4, z_m: 0.0, yaw_deg: -7}
    # Natural clip lengths (duration_s only cuts turn_in_place at +-90 deg and back at 0): 28.5 s.
    motion:
      - {clip: stand, duration_s: 1.5}
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 3.1}   # whole body to +90 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 2.6}  # and back to 0
      - {clip: raise_hand, side: left}                             # 4.0 s
      - {clip: bend_forward, angle_deg: 30}                        # 5.0 s
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 3.1}  # whole body to -90 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 2.6}   # and back to 0
      - {clip: raise_both_hands, hold_s: 1.2}                      # 3.6 s
      - {clip: wave, side: right, hold_s: 1.0}                     # 3.0 s
props:
  - {kind: table, position_m: [1.5, 0, -0.9], yaw_deg: 15}
  - {kind: chair, position_m: [-1.2, 0, -0.5], yaw_deg: 40}
  - {kind: cupboard, position_m: [1.0, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 3.4]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
