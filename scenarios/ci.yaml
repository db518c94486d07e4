# The CI suite: what the README's test command runs and checks against the committed baseline
# (reports/baseline/ci). Small on purpose: about 260 frames, well under a minute on 2 cores.
suite: ci
description: CI regression suite (torso orientation, floor position, posture, several people, the simulated detectors) for the built-in estimators
scenarios:
  - wave_kinect.yaml
  - turn_in_place.yaml
  - ci_sitting.yaml
  - ci_lying.yaml
  - ci_two_people.yaml
  - ci_four_people.yaml
estimators: [floor_centroid, torso_pca, kinect_skeleton, openpose_body25]
check:
  # Results are deterministic: on the same binary and Mesa nothing moves. These tolerances
  # allow rounding and small, deliberate changes; a larger change must rewrite the baseline
  # (posebench baseline) in a commit that says why.
  default_tolerance_percent: 0.5
  tolerances:
    torso_yaw.mean_error_deg: 0.5
    torso_yaw.max_error_deg: 2.0
    floor_position.mean_error_m: 0.005
    floor_position.max_error_m: 0.02
    detection.dp_percent: 1.0
  bounds:
    # Absolute floors, whatever the baseline says: a reference estimator that falls below
    # these is broken, not merely worse. One for every figure the reference estimators give
    # (torso_pca: detection, torso_yaw; floor_centroid: detection, floor_position, posture),
    # each with a wide margin over the worst scenario of the baseline (in brackets), so that
    # only a real breakage crosses it. The torso yaw of ci_lying is undefined (null) in the
    # baseline and the run alike and is not held (bench/check.h).
    detection.dp_percent: {min: 80}                 # [100 %]
    detection.false_detections: {max: 3}            # [0 frames: the person is always in view]
    torso_yaw.dp_percent: {min: 90}                 # [100 %]
    torso_yaw.mean_error_deg: {max: 15}             # [6.3 deg, wave_kinect]
    torso_yaw.median_error_deg: {max: 10}           # [4.2 deg, turn_in_place]
    torso_yaw.std_error_deg: {max: 20}              # [10.2 deg, wave_kinect]
    torso_yaw.max_error_deg: {max: 90}              # [48 deg, wave_kinect]; a front/back flip is 180
    floor_position.mean_error_m: {max: 0.3}         # [0.128 m, ci_sitting]
    floor_position.median_error_m: {max: 0.3}       # [0.155 m, ci_sitting]
    floor_position.std_error_m: {max: 0.2}          # [0.088 m, ci_sitting]
    floor_position.max_error_m: {max: 0.5}          # [0.269 m, ci_sitting]
    posture.accuracy_percent: {min: 70}             # [88.3 %, ci_sitting]
    # Several people: the depth reference estimators follow one person, so they find 1 of 2
    # and 1 of 4 (DP and MOTA 50 % and 25 %); the floor error of whoever they follow grows when
    # the walker passes behind the others.
    ci_two_people/floor_centroid/detection.dp_percent: {min: 40}     # [50 %]
    ci_two_people/torso_pca/detection.dp_percent: {min: 40}          # [50 %]
    ci_two_people/torso_pca/torso_yaw.dp_percent: {min: 40}          # [50 %]
    ci_four_people/floor_centroid/detection.dp_percent: {min: 20}    # [25 %]
    ci_four_people/floor_centroid/floor_position.max_error_m: {max: 1.0}  # [0.63 m]
    ci_four_people/floor_centroid/floor_position.std_error_m: {max: 0.4}  # [0.22 m]
    ci_four_people/torso_pca/detection.dp_percent: {min: 20}         # [25 %]
    ci_four_people/torso_pca/torso_yaw.dp_percent: {min: 20}         # [25 %]
    ci_four_people/torso_pca/floor_position.max_error_m: {max: 1.0}  # [0.54 m]
    tracking.mota_percent: {min: 15}                # [25 %, ci_four_people, one-person methods]
    tracking.identity_switches: {max: 3}            # [0]
    # The simulated detectors, scored as estimators (what a method built on them starts from).
    kinect_skeleton/detection.dp_percent: {min: 45}     # [62 %, ci_four_people: the walker hidden]
    kinect_skeleton/torso_yaw.dp_percent: {min: 45}     # [62 %]
    kinect_skeleton/tracking.mota_percent: {min: 45}    # [62 %]
    kinect_skeleton/torso_yaw.mean_error_deg: {max: 20} # [10.4 deg; paper 000's OpenNI: 10.15]
    kinect_skeleton/torso_yaw.max_error_deg: {max: 90}  # [32 deg]
    kinect_skeleton/joints.ade_m: {max: 0.2}            # [0.109 m]
    openpose_body25/detection.dp_percent: {min: 80}     # [98.3 %]
    openpose_body25/detection.false_detections: {max: 10}  # [2 people]
    openpose_body25/image_joints.pck_percent: {min: 85}    # [97.4 %]
    openpose_body25/image_joints.mean_error_px: {max: 15}  # [6.6 px]
  # CI machines are shared and noisy: speed fails only when an estimator's cost relative to
  # the reference workload measured in the same run doubles.
  speed_tolerance_ratio: 2.0
