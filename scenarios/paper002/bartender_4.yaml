name: paper002_bartender_4
description: >-
  Paper 002's bartending setting, four customers (the most the paper had before the robot) -
  two at the bar from the start, a third walks in from the right at 4 s, a fourth from the
  left at 18 s behind the others (overlapping them in the image) and waits behind the left
  customer; he leaves at 39 s and she steps forward to the bar. All order by raising a hand,
  waving and pointing (arms across the others' images) and touch their faces or drink (hands
  in front of faces, merged blobs). The right customer grabs a bottle from the bar at 43 s,
  lifts it to his mouth and puts it back; the bottles were put out after the empty bar was
  recorded (in_empty_scene: false).
fps: 15
frames: 900              # 60 s
seed: 204
people:
  # Skin type II, at the bar's left end, 1.9 m from the camera; leaves to -X at 39 s.
  - preset: male_p50
    start: {x_m: -0.7, z_m: 0.6, yaw_deg: 20}
    motion:
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}                      # seeking attention
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 2}
      - {clip: wave, side: left}                             # in front of her
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 3}
      - {clip: point_sideways, side: left, angle_deg: 60}
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 2}
      - {clip: leave_view, side: right}
      - {clip: stand, duration_s: 30}
  # Skin type VI, at the middle of the bar 2.25 m from the camera, between and behind the two.
  - preset: female_p50
    start: {x_m: 0.05, z_m: 0.25, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 5}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: point_sideways, side: left, angle_deg: 60}    # behind him
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 4}
      - {clip: raise_both_hands}
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left}
      - {clip: stand, duration_s: 20}
  # Skin type IV. Waits out of view, walks in from +X to the bar's right end, 1.9 m away.
  - preset: male_p05
    start: {x_m: 3.0, z_m: 0.0, yaw_deg: -90}
    motion:
      - {clip: stand, duration_s: 4}
      # World path (3, 0) -> (1.4, 0) -> (0.65, 0.2) -> (0.65, 0.6), in his start frame.
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 1.6], [0.2, 2.35], [0.6, 2.35]]}
      - {clip: stand, duration_s: 2}
      - {clip: wave, side: right}                            # seeking attention, in front of her
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right, hold_s: 2}         # drinks
      - {clip: stand, duration_s: 3}
      - {clip: point_sideways, side: right, angle_deg: 60}
      - {clip: stand, duration_s: 3}
      - {clip: lift_bottle, side: left, prop: 3, hold_s: 1.5}  # the blue bottle, to his mouth and back
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 13}
  # Skin type I. Waits out of view, walks in from -X 3 m from the camera, behind the others,
  # to wait 2.4 m away right behind the left customer; steps up when he has gone.
  - preset: female_p05
    start: {x_m: -3.0, z_m: -0.5, yaw_deg: 90}
    motion:
      - {clip: stand, duration_s: 18}
      # World path (-3, -0.5) -> (-1.3, -0.5) -> (-0.65, -0.3) -> (-0.65, 0.1).
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 1.7], [-0.2, 2.35], [-0.6, 2.35]]}
      - {clip: stand, duration_s: 3}
      - {clip: wave, side: right}                            # half hidden behind him
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left}
      - {clip: stand, duration_s: 9}
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 0.5]]}   # forward to (-0.65, 0.6)
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 2}
      - {clip: point_sideways, side: left, angle_deg: 60}    # in front of the middle one
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 20}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles at the customers' edge of the counter (its front is at z = 1.35), put out after the
  # empty bar was recorded, where they fall between the customers in the image; the right
  # customer reaches props[3] with his left hand.
  - {kind: bottle, position_m: [-0.16, 1.05, 1.42], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [0.17, 1.05, 1.42], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.8, 1.05, 1.40], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
  - {kind: bottle, position_m: [-0.52, 1.05, 1.46], params: {height_m: 0.28, label: 0}, color_rgb: [0.70, 0.10, 0.12], in_empty_scene: false}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.2 - 2.5 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
