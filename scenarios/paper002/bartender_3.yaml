name: paper002_bartender_3
description: >-
  Paper 002's bartending setting, three customers and sudden illumination changes - one at the
  bar, one beside and behind him, and a tall third further back between their images (blobs
  overlap) seeking attention over their heads; the right customer leaves at 28 s and the tall
  one steps forward to the bar; the light drops at once to under half at 30 s and comes back at
  once at 48 s. The left customer grabs a bottle from the bar at 28 s, lifts it to his mouth
  (into the sudden dark) and puts it back; the bottles were put out after the empty bar was
  recorded (in_empty_scene: false).
fps: 15
frames: 900              # 60 s
seed: 203
light:
  changes:
    - {time_s: 30, ramp_s: 0.1, ambient_scale: 0.45, directional_scale: 0.4}
    - {time_s: 48, ramp_s: 0, ambient_scale: 1.0, directional_scale: 1.0}
people:
  # Skin type IV, at the bar's left half, 1.85 m from the camera; his arms reach across in
  # front of the others.
  - preset: male_p05
    start: {x_m: -0.5, z_m: 0.65, yaw_deg: 15}
    motion:
      - {clip: stand, duration_s: 2}
      - {clip: wave, side: left}                             # seeking attention
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: point_sideways, side: left, angle_deg: 60}
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 3}
      - {clip: lift_bottle, side: right, prop: 1}            # the green bottle, to his mouth and back
      - {clip: raise_hand, side: right}                      # (in the sudden dark)
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 13}
  # Skin type III, at the bar's right half 2.2 m from the camera; leaves to +X (the image's
  # right) at 28 s.
  - preset: female_p95
    start: {x_m: 0.5, z_m: 0.3, yaw_deg: -13}
    motion:
      - {clip: stand, duration_s: 4}
      - {clip: hand_to_face, side: left}
      - {clip: stand, duration_s: 2}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: point_sideways, side: right, angle_deg: 45}   # behind him
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right, hold_s: 2}         # drinks
      - {clip: stand, duration_s: 2}
      - {clip: leave_view, side: left}
      - {clip: stand, duration_s: 40}
  # Skin type V, 1.90 m tall, 2.65 m from the camera behind the gap between the two (partly
  # hidden); after the right customer has gone, steps forward to the bar.
  - preset: male_p95
    start: {x_m: 0.15, z_m: -0.15, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}                      # over the others' heads
      - {clip: stand, duration_s: 4}
      - {clip: wave, side: left}
      - {clip: stand, duration_s: 6}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 12}
      # World path (0.15, -0.15) -> (0.15, 0.2) -> (0.3, 0.35) -> (0.3, 0.7).
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 0.35], [0.15, 0.5], [0.15, 0.85]]}
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right}
      - {clip: stand, duration_s: 3}
      - {clip: wave, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 20}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles at the customers' edge of the counter (its front is at z = 1.35), put out after the
  # empty bar was recorded, where they fall between the customers in the image; the left
  # customer reaches props[1] with his right hand.
  - {kind: bottle, position_m: [-0.6, 1.05, 1.40], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [-0.09, 1.05, 1.42], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.43, 1.05, 1.42], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
  - {kind: bottle, position_m: [0.52, 1.05, 1.46], params: {height_m: 0.28, label: 0}, color_rgb: [0.70, 0.10, 0.12], in_empty_scene: false}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.2 - 2.5 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
