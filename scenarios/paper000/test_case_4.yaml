name: paper000_test_case_4
description: >-
  Paper 000's kind of test sequence 4 - one user (short woman, teal short-sleeved shirt, long
  fair hair) roughly facing a Kinect v1 at 1.8 m in a cluttered office, waving, stretching,
  turning the torso, turning in place to +90 deg and back, bending and raising a hand for 28 s at
  30 fps (Table 1's OpenNI comparison).
fps: 30
frames: 840             # 28 s, as a Kinect v1 records
seed: 104
room: {floor: true, walls: true, clutter: true}
people:
  - preset: female_p05
    look: {shirt_rgb: [0.15, 0.55, 0.60], shirt_rgb2: [0.08, 0.30, 0.35], shirt_pattern: noise, sleeves: short, hair: long}
    start: {x_m: 0.2, z_m: 0.0, yaw_deg: -10}
    # Natural clip lengths (duration_s only cuts turn_in_place at +90 deg and back at 0): 29.0 s.
    motion:
      - {clip: wave, side: right}                                  # 4.0 s
      - {clip: stretch, hold_s: 1.0}                               # 4.0 s
      - {clip: turn_torso, angle_deg: 45, hold_s: 0.5}             # 6.9 s, +-45 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 3.1}   # whole body to +90 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 2.6}  # and back to 0
      - {clip: bend_forward, angle_deg: 35}                        # 5.0 s
      - {clip: raise_hand, side: left, hold_s: 1.0}                # 3.4 s
props:
  - {kind: table, position_m: [1.3, 0, -0.7], yaw_deg: 10}
  - {kind: chair, position_m: [-1.2, 0, -0.7], yaw_deg: 30}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.25, 1.8]
    look_at_m: [0.0, 1.15, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
