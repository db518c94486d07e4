name: paper002_bartender_2
description: >-
  Paper 002's bartending setting, two customers and a gradual illumination change - one
  customer at the bar from the start, a second walks in behind him (their images overlap) and
  stands beside and behind him; both order by raising a hand, pointing and waving (his arm
  passes in front of her), touch their faces and drink (hands in front of faces); the light
  dims to half over 8 s at 20 s and comes back over 6 s at 42 s (paper 002 adapts its
  skin-colour model to such changes); he grabs a bottle from the bar, lifts it to his mouth and
  puts it back at 37 s, and leaves at 55 s. The bottles were put out after the empty bar was
  recorded (in_empty_scene: false).
fps: 15
frames: 900              # 60 s
seed: 202
light:
  changes:
    - {time_s: 20, ramp_s: 8, ambient_scale: 0.5, directional_scale: 0.5}
    - {time_s: 42, ramp_s: 6, ambient_scale: 1.0, directional_scale: 1.0}
people:
  # Skin type II, at the bar's left half 1.9 m from the camera, turned towards it.
  - preset: male_p50
    start: {x_m: -0.35, z_m: 0.6, yaw_deg: 11}
    motion:
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}                      # seeking attention
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 4}
      - {clip: point_sideways, side: left, angle_deg: 70}    # in front of her
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks (in the dimming light)
      - {clip: stand, duration_s: 3}
      - {clip: wave, side: left}
      - {clip: stand, duration_s: 2}
      - {clip: lift_bottle, side: right, prop: 1, hold_s: 1}  # the green bottle, to his mouth and back
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}
      - {clip: stand, duration_s: 2}
      - {clip: leave_view, side: right}                      # out to -X (the image's left)
      - {clip: stand, duration_s: 8}
  # Skin type I. Waits out of view, walks in 2.8 m from the camera, behind the first customer,
  # and comes forward to the bar's right half, 2.25 m from the camera (0.35 m behind him).
  - preset: female_p05
    start: {x_m: -2.8, z_m: -0.3, yaw_deg: 90}
    motion:
      - {clip: stand, duration_s: 6}
      # World path (-2.8, -0.3) -> (-0.3, -0.3) -> (0.4, -0.15) -> (0.4, 0.25), in her start frame.
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 2.5], [-0.15, 3.2], [-0.55, 3.2]]}
      - {clip: stand, duration_s: 2}
      - {clip: wave, side: left}                             # seeking attention
      - {clip: stand, duration_s: 2}
      - {clip: point_sideways, side: left, angle_deg: 50}
      - {clip: stand, duration_s: 2.5}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: wave, side: right}
      - {clip: stand, duration_s: 20}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles at the customers' edge of the counter (its front is at z = 1.35), put out after the
  # empty bar was recorded, where they fall between the customers in the image; he reaches
  # props[1] with his right hand.
  - {kind: bottle, position_m: [-0.45, 1.05, 1.40], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [0.02, 1.05, 1.42], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.38, 1.05, 1.42], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
  - {kind: bottle, position_m: [0.5, 1.05, 1.46], params: {height_m: 0.28, label: 0}, color_rgb: [0.70, 0.10, 0.12], in_empty_scene: false}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.2 - 2.5 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
