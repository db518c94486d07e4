name: ci_bartender
description: >-
  Paper 002's bartending setting, short (CI) - four customers before the robot bartender's
  Kinect v1 behind a 1.05 m bar: one touches his face (hand and face blobs merge), one raises
  a hand, a tall one behind the gap between them waves (overlapping them), and one walks in
  from the right and raises a hand.
fps: 15
frames: 180              # 12 s
seed: 231
people:
  # Skin type IV, near the bar's left half.
  - preset: male_p05
    start: {x_m: -0.6, z_m: 0.6, yaw_deg: 16}
    motion:
      - {clip: stand, duration_s: 1}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 1}
      - {clip: wave, side: left}                             # in front of the tall one
      - {clip: stand, duration_s: 5}
  # Skin type VI, near the bar's right half.
  - preset: female_p50
    start: {x_m: 0.4, z_m: 0.6, yaw_deg: -12}
    motion:
      - {clip: stand, duration_s: 2}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 8}
  # Skin type V, 2.5 m from the camera behind the gap between the two.
  - preset: male_p95
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 4}
      - {clip: wave, side: right}
      - {clip: stand, duration_s: 5}
  # Skin type I, walks in from +X (the image's right) at once, to the bar's right end.
  - preset: female_p05
    start: {x_m: 0.0, z_m: 0.0, yaw_deg: 0}
    motion:
      # World path: the placement frame is the world's.
      - {clip: follow_path, path_xz_m: [[2.8, -0.1], [1.4, -0.1], [0.85, -0.05], [0.85, 0.3]]}
      - {clip: stand, duration_s: 1}
      - {clip: raise_hand, side: right}
      - {clip: stand, duration_s: 5}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles put out after the empty bar was recorded: foreground to the skin tracker, whose
  # object colour classes track them (the sequence's frames are as without this).
  - {kind: bottle, position_m: [-0.48, 1.05, 1.5], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [-0.12, 1.05, 1.55], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.11, 1.05, 1.5], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.2 - 2.5 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
