name: ci_torso_rgbd_two_users
description: >-
  CI cut of paper 000's two-user sequence (scenarios/paper000/two_users.yaml): its first 10 s,
  one user at the counter and a second walking in beside her.
fps: 30
frames: 300             # the first 10 s of two_users
seed: 107
room: {floor: true, walls: true, clutter: true}
people:
  # In view from the start; leaves towards +X (leave_view: turns to her left, walks 3 m out).
  - preset: female_p50
    body: {height_m: 1.68}
    look: {skin_rgb: [0.80, 0.62, 0.48], shirt_rgb: [0.50, 0.10, 0.20], shirt_rgb2: [0.90, 0.80, 0.80], shirt_pattern: stripes, sleeves: long, hair: short, hair_rgb: [0.12, 0.08, 0.05]}
    start: {x_m: 0.5, z_m: 0.0, yaw_deg: -9}
    motion:
      - {clip: stand, duration_s: 1.0}
      - {clip: raise_hand, side: left}                             # 4.0 s
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 3.1}   # whole body to +90 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 2.6}  # and back
      - {clip: wave, side: left}                                   # 4.0 s (her left: away from him)
      - {clip: leave_view, side: left}                             # from 14.7 s, out to x = 3.5 m
  # Out of view at x = -3.5 m (facing +X) for 3 s, then enter_view walks 3 m in to x = -0.5 m
  # and turns to face +Z, the camera.
  - preset: male_p95
    body: {height_m: 1.82, width_factor: 1.05}
    look: {skin_rgb: [0.66, 0.48, 0.34], shirt_rgb: [0.12, 0.16, 0.32], shirt_rgb2: [0.70, 0.72, 0.78], shirt_pattern: checks, sleeves: short, hair: short, hair_rgb: [0.06, 0.05, 0.05]}
    start: {x_m: -3.5, z_m: 0.0, yaw_deg: 90}
    motion:
      - {clip: stand, duration_s: 3.0}
      - {clip: enter_view, side: right}                            # walks in from -X
      - {clip: raise_both_hands}                                   # 4.0 s
      - {clip: turn_torso, angle_deg: 45, hold_s: 0.5}             # 6.9 s, +-45 deg
      - {clip: wave, side: right}                                  # his right: away from her
props:
  - {kind: table, position_m: [1.9, 0, -1.4], yaw_deg: 15}
  - {kind: chair, position_m: [-1.7, 0, -1.3], yaw_deg: 40}
  - {kind: cupboard, position_m: [0.0, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 3.0]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
