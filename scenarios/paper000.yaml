# Paper 000's experiment (Table 1): six single-user sequences of about 28 s before a Kinect v1
# in an office, the user roughly facing the camera and raising hands, rotating, bending and
# stretching. `posebench report` shows the paper's figures beside the run's: OpenNI's column
# against kinect_skeleton (the simulated NiTE tracker of sim/sensors/kinect_skeleton.h), the
# paper's own against its method once issue 11 lands (torso_rgbd).
suite: paper000
description: Paper 000's six test sequences (torso yaw of one user; OpenNI's comparison)
scenarios:
  - paper000/test_case_1.yaml
  - paper000/test_case_2.yaml
  - paper000/test_case_3.yaml
  - paper000/test_case_4.yaml
  - paper000/test_case_5.yaml
  - paper000/test_case_6.yaml
estimators: [kinect_skeleton, torso_pca]
