# The CI suite: what the README's test command runs and checks against the committed baseline
# (reports/baseline/ci). Small on purpose: about 1310 frames, a few minutes on 2 cores.
suite: ci
description: CI regression suite (torso orientation, floor position, posture, several people, the simulated detectors, paper 002's bar and head turning, paper 000's torso from RGB-D) for the built-in estimators
scenarios:
  - wave_kinect.yaml
  - turn_in_place.yaml
  - ci_sitting.yaml
  - ci_lying.yaml
  - ci_two_people.yaml
  - ci_four_people.yaml
  - ci_bartender.yaml
  - ci_head_turning.yaml
  - ci_torso_rgbd.yaml
  - ci_torso_rgbd_two_users.yaml
estimators: [floor_centroid, torso_pca, kinect_skeleton, openpose_body25, skin_tracker, face_pose_lsm, torso_rgbd]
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
    # Paper 002's bar (ci_bartender: four customers behind a 1.05 m counter, the image ends at
    # their hips): the depth references follow one person of four, whose floor position is the
    # upper body's over the bar.
    ci_bartender/floor_centroid/detection.dp_percent: {min: 10}          # [20.1 %]
    ci_bartender/floor_centroid/detection.false_detections: {max: 80}    # [39 people]
    ci_bartender/floor_centroid/floor_position.mean_error_m: {max: 0.7}  # [0.35 m]
    ci_bartender/floor_centroid/floor_position.std_error_m: {max: 0.7}   # [0.38 m]
    ci_bartender/floor_centroid/floor_position.max_error_m: {max: 1.5}   # [0.99 m]
    ci_bartender/floor_centroid/tracking.mota_percent: {min: 5}          # [14.6 %]
    ci_bartender/torso_pca/detection.dp_percent: {min: 12}               # [25.1 %]
    ci_bartender/torso_pca/torso_yaw.dp_percent: {min: 12}               # [25.1 %]
    ci_bartender/torso_pca/detection.false_detections: {max: 20}         # [4 people]
    ci_bartender/torso_pca/floor_position.mean_error_m: {max: 0.8}       # [0.47 m]
    ci_bartender/torso_pca/floor_position.std_error_m: {max: 0.7}        # [0.42 m]
    ci_bartender/torso_pca/floor_position.max_error_m: {max: 1.5}        # [1.0 m]
    # Head turning (ci_head_turning): past 70 deg of head yaw the body turns too, until it faces
    # away, and torso_pca reports the camera-facing half: errors near 180 deg are its ambiguity.
    ci_head_turning/torso_pca/torso_yaw.mean_error_deg: {max: 50}        # [31 deg]
    ci_head_turning/torso_pca/torso_yaw.std_error_deg: {max: 80}         # [56 deg]
    ci_head_turning/torso_pca/torso_yaw.max_error_deg: {max: 180}        # [179 deg]
    # skin_tracker (paper 002) on ci_bartender and ci_head_turning; people are its faces, so a
    # customer facing away is missed and a hand taken for a face is a false person.
    skin_tracker/detection.dp_percent: {min: 50}                         # [66.9 %, bartender]
    skin_tracker/detection.false_detections: {max: 300}                  # [131 people]
    skin_tracker/tracking.mota_percent: {min: 30}                        # [47.9 %]
    skin_tracker/tracking.identity_switches: {max: 10}                   # [2]
    skin_tracker/blobs.face_detection_rate_percent: {min: 80}            # [93.0 %, bartender]
    ci_head_turning/skin_tracker/blobs.face_detection_rate_percent: {min: 90}  # [98.8 %]
    skin_tracker/blobs.detection_rate_percent: {min: 45}                 # [56.6 %, head turning]
    skin_tracker/blobs.precision_percent: {min: 15}                      # [24.9 %]
    skin_tracker/blobs.classification_accuracy_percent: {min: 45}        # [60.9 %, bartender]
    skin_tracker/blobs.left_hand_detection_rate_percent: {min: 30}       # [49.2 %]
    ci_bartender/skin_tracker/blobs.right_hand_detection_rate_percent: {min: 15}  # [27.7 %]
    # (ci_head_turning's right hand hangs below the image: 0 %, held by the baseline alone.)
    skin_tracker/blobs.identity_switches: {max: 90}                      # [35]
    skin_tracker/blobs.identity_switches_per_person_minute: {max: 110}   # [38.5]
    # The bar's three bottles (put out after the empty bar), tracked by their colour classes;
    # the issue: each in at least 95 % of the frames where it is visible.
    ci_bartender/skin_tracker/objects.worst_detection_rate_percent: {min: 95}  # [99.4 %]
    ci_bartender/skin_tracker/objects.detection_rate_percent: {min: 95}  # [99.4 %]
    ci_bartender/skin_tracker/objects.identity_switches: {max: 5}        # [0]
    ci_bartender/skin_tracker/objects.precision_percent: {min: 10}       # [19.5 %: shirts of the glass colours]
    # face_pose_lsm (paper 002's head yaw, on skin_tracker's faces) on the same two. The
    # success-by-angle figures (head_yaw.success_LLL_UUU_percent) are held by the baseline.
    face_pose_lsm/detection.dp_percent: {min: 50}                        # [59.9 %, bartender]
    face_pose_lsm/detection.false_detections: {max: 40}                  # [10 people]
    face_pose_lsm/tracking.mota_percent: {min: 40}                       # [69.5 %]
    face_pose_lsm/head_yaw.dp_percent: {min: 50}                         # [59.9 %]
    face_pose_lsm/head_yaw.success_percent: {min: 40}                    # [57.6 %, bartender]
    ci_head_turning/face_pose_lsm/head_yaw.success_percent: {min: 85}    # [98.7 %; the issue: 90 up to 60 deg]
    face_pose_lsm/head_yaw.mean_error_deg: {max: 20}                     # [9.3 deg]
    face_pose_lsm/head_yaw.median_error_deg: {max: 10}                   # [3.5 deg]
    face_pose_lsm/head_yaw.std_error_deg: {max: 30}                      # [16.3 deg]
    face_pose_lsm/head_yaw.max_error_deg: {max: 90}                      # [49.9 deg]
  # CI machines are shared and noisy: speed fails only when an estimator's cost relative to
  # the reference workload measured in the same run doubles.
    torso_rgbd/detection.dp_percent: {min: 60}                           # [94.8 %, ci_torso_rgbd]
    torso_rgbd/torso_yaw.dp_percent: {min: 85}                           # [94.8 %]
    torso_rgbd/torso_yaw.mean_error_deg: {max: 8}                        # [2.83 deg; paper 000's Table 1: 6.23]
    torso_rgbd/torso_yaw.median_error_deg: {max: 5}                      # [1.8 deg]
    torso_rgbd/torso_yaw.std_error_deg: {max: 10}                        # [4.1 deg; paper 000: 5.73]
    torso_rgbd/torso_yaw.max_error_deg: {max: 90}                        # [39 deg]
    torso_rgbd/joints.l_shoulder.ade_m: {max: 0.08}                      # [0.034 m]
    torso_rgbd/joints.r_shoulder.ade_m: {max: 0.08}                      # [0.036 m]
    torso_rgbd/joints.ade_m: {max: 0.35}                                 # [0.080 m; elbows 0.06-0.10, wrists 0.10-0.16; the bar 0.18]
    torso_rgbd/tracking.mota_percent: {min: 40}                          # [94.8 %]
    torso_rgbd/tracking.identity_switches: {max: 5}                      # [0]
    ci_torso_rgbd_two_users/torso_rgbd/torso_yaw.dp_percent: {min: 50}   # [67.5 %: the man walks in side on]
    ci_torso_rgbd_two_users/torso_rgbd/detection.false_detections: {max: 100}  # [42]
    ci_torso_rgbd_two_users/torso_rgbd/torso_yaw.mean_error_deg: {max: 25}     # [12.5 deg: a pair swapped side on]
    ci_torso_rgbd_two_users/torso_rgbd/torso_yaw.std_error_deg: {max: 50}      # [34 deg]
    ci_torso_rgbd_two_users/torso_rgbd/torso_yaw.max_error_deg: {max: 180}     # [175 deg]
    ci_torso_rgbd_two_users/torso_rgbd/joints.l_shoulder.ade_m: {max: 0.15}    # [0.057 m]
    ci_torso_rgbd_two_users/torso_rgbd/joints.r_shoulder.ade_m: {max: 0.15}    # [0.063 m]
    ci_bartender/torso_rgbd/torso_yaw.dp_percent: {min: 55}              # [75.3 %: four customers, hands at faces]
    ci_bartender/torso_rgbd/detection.false_detections: {max: 60}        # [27]
    ci_bartender/torso_rgbd/torso_yaw.std_error_deg: {max: 16}           # [7.8 deg]
    # [97.7 deg: one frame of a customer whose hand is at his face and whose neighbour's arm
    # crosses his chest; torso_rgbd's 90 above is for one user; a front/back flip is 180]
    ci_bartender/torso_rgbd/torso_yaw.max_error_deg: {max: 135}
    ci_bartender/torso_rgbd/joints.l_shoulder.ade_m: {max: 0.15}         # [0.070 m]
    ci_bartender/torso_rgbd/joints.r_shoulder.ade_m: {max: 0.2}          # [0.097 m]
    ci_head_turning/torso_rgbd/torso_yaw.mean_error_deg: {max: 20}       # [8.3 deg: the body turns with the head]
    ci_head_turning/torso_rgbd/torso_yaw.std_error_deg: {max: 30}        # [13.1 deg]
    ci_head_turning/torso_rgbd/torso_yaw.max_error_deg: {max: 180}       # [74 deg]
    ci_head_turning/torso_rgbd/joints.l_shoulder.ade_m: {max: 0.15}      # [0.066 m]
    ci_head_turning/torso_rgbd/joints.r_shoulder.ade_m: {max: 0.15}      # [0.069 m]
    ci_torso_rgbd/kinect_skeleton/detection.dp_percent: {min: 0}         # [0 %: NiTE never registers her, as OpenNI in Table 1's cases 5 and 6]
    ci_torso_rgbd/kinect_skeleton/torso_yaw.dp_percent: {min: 0}         # [0 %]
    ci_torso_rgbd/kinect_skeleton/tracking.mota_percent: {min: 0}        # [0 %]
    ci_torso_rgbd/torso_pca/torso_yaw.max_error_deg: {max: 180}          # [91 deg: turned side on]
    ci_torso_rgbd_two_users/floor_centroid/detection.dp_percent: {min: 50}    # [64.5 %: one person of two]
    ci_torso_rgbd_two_users/torso_pca/detection.dp_percent: {min: 50}         # [64.5 %]
    ci_torso_rgbd_two_users/torso_pca/torso_yaw.dp_percent: {min: 50}         # [64.5 %]
    ci_torso_rgbd_two_users/face_pose_lsm/detection.false_detections: {max: 200}  # [117: hands taken for faces]
  speed_tolerance_ratio: 2.0
