name: paper002_attention_seeking
description: >-
  Paper 002's attention rule (from the robot bartender's user study) - a customer seeks the
  robot's attention when (a) close to the bar and (b) the torso is turned towards the robot.
  Five people near the bar (under 1 m from its edge) and far from it (over 2 m), torsos towards
  or away from the robot, turning (turn_torso) and one walking from far to near; the ground
  truth's floor positions and torso yaws give the true attention state per frame.
fps: 15
frames: 450              # 30 s
seed: 221
people:
  # Near (0.75 m from the bar edge), facing the robot; turns away to his left and back, then to
  # his right and back (seeking only while turned towards it).
  - preset: male_p50
    start: {x_m: -0.45, z_m: 0.6, yaw_deg: 13}
    motion:
      - {clip: stand, duration_s: 4}
      - {clip: turn_torso, angle_deg: 100, hold_s: 3}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}
      - {clip: stand, duration_s: 10}
  # Near (0.6 m from the bar edge), side-on talking to him (feet facing -X); her torso turns
  # to the robot (torso yaw -5 deg), holds 3 s, and away (-185 deg), holds 3 s.
  - preset: female_p95
    start: {x_m: 0.3, z_m: 0.75, yaw_deg: -95}
    motion:
      - {clip: stand, duration_s: 6}
      - {clip: turn_torso, angle_deg: 90, hold_s: 3}
      - {clip: stand, duration_s: 3}
      - {clip: hand_to_face, side: left}
      - {clip: stand, duration_s: 10}
  # Far (2.05 m from the bar edge, 3.2 m from the camera), facing the robot and waving: not
  # seeking attention by the rule (too far).
  - preset: female_p50
    start: {x_m: -1.4, z_m: -0.7, yaw_deg: 24}
    motion:
      - {clip: stand, duration_s: 8}
      - {clip: wave, side: left}
      - {clip: stand, duration_s: 3}
      - {clip: turn_torso, angle_deg: 60, hold_s: 2}
      - {clip: stand, duration_s: 10}
  # Far (2.35 m from the bar edge), back to the bar, drinking.
  - preset: male_p95
    start: {x_m: 0.25, z_m: -1.0, yaw_deg: 180}
    motion:
      - {clip: stand, duration_s: 12}
      - {clip: hand_to_face, side: right, hold_s: 2}
      - {clip: stand, duration_s: 20}
  # Far (2.45 m from the bar edge) facing the bar, then walks up to it (0.85 m from its edge):
  # seeking attention from his arrival on.
  - preset: male_p05
    start: {x_m: 1.2, z_m: -1.1, yaw_deg: 0}
    motion:
      - {clip: stand, duration_s: 7}
      # World path (1.2, -1.1) -> (1.2, -0.3) -> (0.8, 0.15) -> (0.8, 0.5).
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 0.8], [-0.4, 1.25], [-0.4, 1.6]]}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: left}
      - {clip: stand, duration_s: 20}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles on the customers' side of the counter (static).
  - {kind: bottle, position_m: [0.15, 1.05, 1.5], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20]}
  - {kind: bottle, position_m: [0.05, 1.05, 1.55], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08]}
  - {kind: bottle, position_m: [0.5, 1.05, 1.5], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75]}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.75 - 3.6 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
