name: mocap_walk
description: Real motion capture (CMU subject 02, trial 01, walk) retargeted to the avatar, seen by a Kinect v1.
fps: 15
frames: 45
seed: 5
people:
  - preset: male_p05
    start: {x_m: -0.3, z_m: -1.5, yaw_deg: 0}
    motion:
      - {bvh: cmu_02_01_walk.bvh}
cameras:
  - name: kinect
    model: kinect_v1
    position_m: [2.2, 1.2, 2.4]
    look_at_m: [0.0, 0.9, 0.3]
