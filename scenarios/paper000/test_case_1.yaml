name: paper000_test_case_1
description: >-
  Paper 000's kind of test sequence 1 - one user (median man, plain red short-sleeved shirt)
  roughly facing a Kinect v1 at 1.3 m in a cluttered office, raising a hand, turning in place to
  +90 deg and back, waving, turning the torso, bending and stretching for 28 s at 30 fps
  (Table 1's OpenNI comparison).
fps: 30
frames: 840             # 28 s, as a Kinect v1 records
seed: 101
room: {floor: true, walls: true, clutter: true}
people:
  - preset: male_p50
    look: {shirt_rgb: [0.55, 0.08, 0.10], shirt_pattern: plain, sleeves: short, hair: short, hair_rgb: [0.08, 0.06, 0.05]}
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    # Natural clip lengths (duration_s only cuts turn_in_place at +90 deg and back at 0): 28.6 s.
    motion:
      - {clip: raise_hand, side: right}                            # 4.0 s
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 3.1}   # whole body to +90 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 2.6}  # and back to 0
      - {clip: wave, side: left, hold_s: 1.5}                      # 3.5 s
      - {clip: turn_torso, angle_deg: 45, hold_s: 0.5}             # 6.9 s, +-45 deg
      - {clip: bend_forward, angle_deg: 25}                        # 5.0 s
      - {clip: stretch, hold_s: 0.5}                               # 3.5 s
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
  - {kind: cupboard, position_m: [-0.6, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    # Near: higher and looking level so the head stays in view (the method starts from the face).
    position_m: [0.0, 1.35, 1.3]
    look_at_m: [0.0, 1.3, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
