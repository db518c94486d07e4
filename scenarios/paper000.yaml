# Paper 000's experiment (Table 1): six single-user sequences of 28 s at 30 fps (840 frames each,
# 5040 in all, like the paper's ~5000) before a Kinect v1 in a cluttered office (table, chair,
# cupboard), at 1.3-3.4 m, the user roughly facing the camera and raising hands, turning in
# place to +-90 deg and back, turning the torso, bending and stretching; users of different
# heights, builds, sex and clothes (presets male_p50, female_p50, male_p95, female_p05,
# male_p05, female_p95 with their own looks). Beyond the table: several users (two_users: one
# leaves, one enters, 20 s; four_users: four people, two enter and one leaves, at most three in
# view, 20 s) and an initialisation without a held pose (mid_motion: motion capture starting
# mid-turn and walking towards the camera, 15 s). Every camera records 30 frames of the empty
# office first (the skin tracker's background, which paper 000's method takes its faces from)
# and has the simulated NiTE tracker. `posebench report` shows the paper's figures beside the
# run's: OpenNI's column against kinect_skeleton (sim/sensors/kinect_skeleton.h), the paper's
# own against its method once issue 11 lands (torso_rgbd).
suite: paper000
description: Paper 000's six test sequences (torso yaw of one user; OpenNI's comparison), two multi-user sequences and one starting mid-motion
scenarios:
  - paper000/test_case_1.yaml
  - paper000/test_case_2.yaml
  - paper000/test_case_3.yaml
  - paper000/test_case_4.yaml
  - paper000/test_case_5.yaml
  - paper000/test_case_6.yaml
  - paper000/two_users.yaml
  - paper000/four_users.yaml
  - paper000/mid_motion.yaml
estimators: [torso_rgbd, kinect_skeleton, torso_pca]
