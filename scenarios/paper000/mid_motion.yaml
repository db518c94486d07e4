name: paper000_mid_motion
description: >-
  Paper 000's initialisation without a held pose - one user already in motion at frame 0: real
  motion capture (CMU 131_01, start-walk-stop) from file frame 461, half-way through a turn
  towards the camera (torso about 50 deg from it, turning at about 170 deg/s) and setting off,
  walks 2.4 m towards a Kinect v1 (3.9 m to 1.6 m), stops, then raises a hand, turns in place
  to +90 deg and back and waves; 15 s at 30 fps in a cluttered office.
fps: 30
frames: 450             # 15 s
seed: 109
room: {floor: true, walls: true, clutter: true}
people:
  - preset: male_p05
    body: {height_m: 1.70, width_factor: 1.05}
    look: {skin_rgb: [0.80, 0.62, 0.48], shirt_rgb: [0.40, 0.42, 0.15], shirt_rgb2: [0.20, 0.22, 0.08], shirt_pattern: noise, sleeves: short, hair: short, hair_rgb: [0.55, 0.35, 0.18]}
    start: {x_m: 0.75, z_m: -1.4, yaw_deg: 46}
    motion:
      # The BVH is rebased to start at `start` facing yaw_deg: frame 461 of 994 (120 fps) is
      # mid-turn; the turn ends within 0.3 s and the walk stops at about 2.8 s (4.4 s in all).
      - {bvh: cmu_131_01_start_walk_stop.bvh, first_frame: 461}
      - {clip: raise_hand, side: right, hold_s: 1.0}               # 3.4 s
      - {clip: turn_in_place, side: left, hold_s: 0.5, duration_s: 3.1}   # whole body to +90 deg
      - {clip: turn_in_place, side: right, hold_s: 0.5, duration_s: 2.6}  # and back
      - {clip: wave, side: left, hold_s: 1.0}                      # 3.0 s
props:
  - {kind: table, position_m: [1.5, 0, -0.5], yaw_deg: 15}
  - {kind: chair, position_m: [-1.4, 0, -0.4], yaw_deg: 40}
  - {kind: cupboard, position_m: [-0.8, 0, -3.6], yaw_deg: 0}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.3, 2.5]
    look_at_m: [0.0, 1.15, 0.0]
    sensor: {depth: true, depth_noise: true, rgb_noise: true}
    background_frames: 30   # the empty office, for the skin tracker's background model
    detectors: [kinect_skeleton]
