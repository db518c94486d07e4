name: paper000_four_users
description: >-
  Paper 000 with several users - four people before a Kinect v1 in a cluttered office for 20 s at
  30 fps, 2.3-3.4 m from the camera and 0.85-0.9 m apart, at most three in view at once: a man on
  the left waves, turns the torso and leaves the view towards -X (from 10.9 s); a woman in the
  middle stays all along (hands, turn in place to -90 deg and back, bending); a woman walks in
  from +X (from 1.5 s) to the right of the middle one and raises a hand, turns the torso and
  stretches; a man walks in from -X (from 12 s, once the first has gone) to where the first
  stood, a little nearer, and waves.
fps: 30
frames: 600             # 20 s
seed: 108
room: {floor: true, walls: true, clutter: true, size_m: [10, 3, 8]}   # room to walk out of view
people:
  # Left, 2.9 m from the camera; in view from the start, leaves towards -X (his right).
  - preset: male_p50
    body: {height_m: 1.80, width_factor: 1.05}
    look: {skin_rgb: [0.91, 0.74, 0.62], shirt_rgb: [0.20, 0.45, 0.20], shirt_pattern: plain, sleeves: long, hair: short, hair_rgb: [0.45, 0.30, 0.15]}
    start: {x_m: -0.95, z_m: 0.3, yaw_deg: 18}
    motion:
      - {clip: wave, side: right}                                  # 4.0 s, his right: the outside
      - {clip: turn_torso, angle_deg: 40, hold_s: 0.5}             # 6.9 s, +-40 deg
      - {clip: leave_view, side: right}                            # from 10.9 s, out to x = -3.95 m
  # Middle, 3.4 m from the camera; in view all along.
  - preset: female_p05
    body: {height_m: 1.57}
    look: {skin_rgb: [0.49, 0.33, 0.23], shirt_rgb: [0.85, 0.55, 0.10], shirt_rgb2: [0.40, 0.20, 0.05], shirt_pattern: stripes, sleeves: short, hair: long, hair_rgb: [0.05, 0.04, 0.04]}
    start: {x_m: -0.05, z_m: -0.2, yaw_deg: 1}
    motion:
      - {clip: stand, duration_s: 1.0}
      - {clip: raise_both_hands}                                   # 4.0 s
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 3.1}  # whole body to -90 deg
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 2.6}   # and back
      - {clip: raise_hand, side: left}                             # 4.0 s
      - {clip: bend_forward, angle_deg: 30}                        # 5.0 s
      - {clip: stand, duration_s: 1.0}
  # Right, 3.2 m from the camera; out of view at x = 3.85 m (facing -X) for 1.5 s, then walks in
  # from +X (enter_view side left) to x = 0.85 m and turns to the camera.
  - preset: female_p95
    body: {height_m: 1.70, width_factor: 1.0}
    look: {skin_rgb: [0.96, 0.84, 0.76], shirt_rgb: [0.60, 0.15, 0.55], shirt_rgb2: [0.95, 0.95, 0.95], shirt_pattern: checks, sleeves: long, hair: long, hair_rgb: [0.70, 0.55, 0.30]}
    start: {x_m: 3.85, z_m: 0.0, yaw_deg: -90}
    motion:
      - {clip: stand, duration_s: 1.5}
      - {clip: enter_view, side: left}                             # walks in from +X
      - {clip: raise_hand, side: right}                            # 4.0 s
      - {clip: turn_torso, angle_deg: 50, hold_s: 0.5}             # 6.9 s, +-50 deg
      - {clip: stretch}                                            # 4.5 s
  # Left again, 2.3 m from the camera: waits out of view at x = -3.9 m (facing +X) until the
  # first man has gone, then walks in from -X (enter_view side right) to x = -0.9 m, 0.6 m
  # nearer than the first man stood (their paths cross out of view, 0.6 m apart).
  - preset: male_p05
    body: {height_m: 1.68, width_factor: 1.0}
    look: {skin_rgb: [0.33, 0.22, 0.16], shirt_rgb: [0.75, 0.75, 0.20], shirt_rgb2: [0.20, 0.20, 0.20], shirt_pattern: noise, sleeves: short, hair: short, hair_rgb: [0.04, 0.03, 0.03]}
    start: {x_m: -3.9, z_m: 0.9, yaw_deg: 90}
    motion:
      - {clip: stand, duration_s: 12.0}
      - {clip: enter_view, side: right}                            # walks in from -X
      - {clip: wave, side: right}                                  # his right: the outside
props:
  - {kind: table, position_m: [2.0, 0, -1.6], yaw_deg: 15}
  - {kind: chair, position_m: [-1.9, 0, -1.5], yaw_deg: 40}
  - {kind: cupboard, position_m: [0.3, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.2, 3.2]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
