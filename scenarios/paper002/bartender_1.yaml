name: paper002_bartender_1
description: >-
  Paper 002's bartending setting, one customer - a Kinect v1 (colour 640x480 + depth) on the
  robot bartender behind a 1.05 m bar; she walks in from the right, attracts the robot's
  attention, points towards the bottles, waves, touches her face and drinks (hand in front of
  the face: hand and face blobs merge), grabs one of the bottles on the bar and lifts it to
  her mouth and puts it back, and leaves; the last seconds are the empty bar. The bottles were
  put out after the empty bar was recorded (in_empty_scene: false), so a tracker that learns its
  background from it sees them as objects.
fps: 15
frames: 900              # 60 s
seed: 201
people:
  # Skin type VI. Waits out of view, walks in behind the bar's right end to 1.85 m from the
  # camera, facing the bar.
  - preset: female_p50
    start: {x_m: 2.8, z_m: -0.2, yaw_deg: -90}
    motion:
      - {clip: stand, duration_s: 2}
      # World path (2.8, -0.2) -> (1.0, -0.2) -> (0.1, 0.2) -> (0.1, 0.65), in her start frame.
      - {clip: follow_path, path_xz_m: [[0, 0], [0, 1.8], [0.4, 2.7], [0.85, 2.7]]}
      - {clip: stand, duration_s: 3}
      - {clip: raise_hand, side: right}                      # seeking attention
      - {clip: stand, duration_s: 2.5}
      - {clip: point_sideways, side: left, angle_deg: 50}    # "that one" (towards the bottles)
      - {clip: stand, duration_s: 2}
      - {clip: lift_bottle, side: right, prop: 2, hold_s: 1.5}  # grabs the brown bottle, drinks, puts it back
      - {clip: stand, duration_s: 1}
      - {clip: wave, side: right}
      - {clip: stand, duration_s: 1.5}
      - {clip: hand_to_face, side: right}                    # scratches her nose
      - {clip: stand, duration_s: 1.5}
      - {clip: hand_to_face, side: left, hold_s: 2}          # drinks
      - {clip: stand, duration_s: 2}
      - {clip: hand_to_face, side: right, hold_s: 1.5}
      - {clip: stand, duration_s: 2}
      - {clip: wave, side: left, hold_s: 1}
      - {clip: stand, duration_s: 1.5}
      - {clip: leave_view, side: left}                       # out to +X (the image's right)
      - {clip: stand, duration_s: 10}
props:
  # The bar counter between the customers (z < 1.35) and the robot (z > 1.85).
  - {kind: table, position_m: [0, 0, 1.6], params: {height_m: 1.05, size_x_m: 3.0, size_z_m: 0.5, top_thickness_m: 0.05, leg_width_m: 0.08}, color_rgb: [0.30, 0.18, 0.10]}
  # Bottles at the customers' edge of the counter (its front is at z = 1.35), put out after the
  # empty bar was recorded; she reaches props[2] with her right hand, leaning over the bar.
  - {kind: bottle, position_m: [-0.4, 1.05, 1.42], params: {height_m: 0.30}, color_rgb: [0.10, 0.50, 0.20], in_empty_scene: false}
  - {kind: bottle, position_m: [-0.1, 1.05, 1.40], params: {height_m: 0.25}, color_rgb: [0.45, 0.25, 0.08], in_empty_scene: false}
  - {kind: bottle, position_m: [0.35, 1.05, 1.42], params: {height_m: 0.32}, color_rgb: [0.15, 0.30, 0.75], in_empty_scene: false}
cameras:
  # The robot bartender's head camera: 0.65 m behind the bar at 1.5 m, looking level over the
  # counter at the customers (1.2 - 2.5 m away); the bar's front edge is the bottom of the image.
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.5, 2.5]
    look_at_m: [0.0, 1.5, 0.5]
    background_frames: 30     # the empty bar, for the tracker's background model
