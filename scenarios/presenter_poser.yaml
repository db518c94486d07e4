name: presenter_poser
description: A Poser-style 320x240 presenter movie, facing the camera (paper 004).
fps: 15
frames: 60
seed: 4
people:
  - preset: female_p05
    motion:
      - {clip: raise_both_hands, duration_s: 2}
      - {clip: point_sideways, side: left, duration_s: 2}
cameras:
  - name: camera
    model: pinhole
    width_px: 320
    height_px: 240
    hfov_deg: 50
    position_m: [0.0, 1.1, 3.2]
    look_at_m: [0.0, 1.0, 0.0]
    sensor: {depth: false}
