name: ci_torso_rgbd
description: >-
  CI cut of paper 000's test case 2 (scenarios/paper000/test_case_2.yaml): its first 14 s, one
  user raising both hands, turning the torso and turning in place to -90 deg and back before a
  Kinect v1 at 2.0 m in a cluttered office.
fps: 30
frames: 420             # the first 14 s of test case 2
seed: 102
room: {floor: true, walls: true, clutter: true}
people:
  - preset: female_p50
    look: {shirt_rgb: [0.10, 0.45, 0.25], shirt_rgb2: [0.90, 0.90, 0.85], shirt_pattern: checks, sleeves: long, hair: long}
    start: {x_m: -0.3, z_m: 0.0, yaw_deg: 12}
    # Natural clip lengths (duration_s only cuts turn_in_place at -90 deg and back at 0): 28.6 s.
    motion:
      - {clip: raise_both_hands}                                   # 4.0 s
      - {clip: turn_torso, angle_deg: 50, hold_s: 0.5}             # 6.9 s, +-50 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 3.1}  # whole body to -90 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 2.6}   # and back to 0
      - {clip: stretch, hold_s: 1.0}                               # 4.0 s
      - {clip: wave, side: left, hold_s: 1.5}                      # 3.5 s
      - {clip: bend_forward, angle_deg: 40, hold_s: 0.5}           # 4.5 s
props:
  - {kind: table, position_m: [1.4, 0, -0.8], yaw_deg: 15}
  - {kind: chair, position_m: [-1.3, 0, -0.6], yaw_deg: 40}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 2.0]
    look_at_m: [0.0, 1.05, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
