# The scenario of the report test's fixture run (tests/bench/data/report_run): small and short
# so that re-rendering its worst frames takes a fraction of a second.
name: tiny_turn
description: A person turns in place in front of a small RGB-D camera (report test fixture).
fps: 4
frames: 10
seed: 3
people:
  - preset: default
    start: {x_m: 0.3, z_m: 0.0, yaw_deg: 100}
    motion:
      - {clip: turn_in_place}
cameras:
  - name: kinect
    model: pinhole
    width_px: 320
    height_px: 240
    hfov_deg: 57
    position_m: [0.0, 1.1, 2.8]
    look_at_m: [0.0, 1.0, 0.0]
