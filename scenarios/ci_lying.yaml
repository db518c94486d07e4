name: ci_lying
description: A person lies on the floor with an arm out, seen from a robot's tilting head looking down (paper 003 posture; CI suite).
fps: 15
frames: 30
seed: 12
people:
  - preset: male_p50
    start: {x_m: 0.0, z_m: -0.5, yaw_deg: 90}
    motion:
      - {clip: lie_arm_out, side: left}
cameras:
  - name: kinect
    model: kinect_v1
    rig: robot
    robot_xz_m: [0.0, 2.0]
    robot_yaw_deg: 180
    height_m: 1.2
    pitch_deg: 30
