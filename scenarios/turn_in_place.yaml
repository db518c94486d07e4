name: turn_in_place
description: A person turns in place through 8 headings in front of an RGB-D camera (paper 000 orientation).
fps: 15
frames: 60
seed: 3
people:
  - preset: male_p95
    motion:
      - {clip: turn_in_place}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [0.0, 1.1, 2.8]
    look_at_m: [0.0, 1.0, 0.0]
