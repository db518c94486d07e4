# Paper 002's experiments (Pateraki et al., "Visual human-robot communication in social
# settings", section III), before the robot bartender's Kinect v1 (640x480 colour + depth,
# behind a 1.05 m bar at 1.5 m):
# - skin-colour tracking and hand / face classification of up to four customers ordering drinks
#   (raising a hand, pointing, waving, hands in front of faces so that blobs merge, people
#   entering, leaving and overlapping), with gradual and sudden illumination changes (its
#   Figs. 4 and 5; the paper reports it qualitatively: tracks kept over whole sequences);
# - head-pose (face yaw) estimation of a user turning the head from 0 to +-180 deg in 10 deg
#   steps, in normal and in low light (the paper: success rate over the angle, above 50 % up to
#   120 deg; its Fig. 8);
# - the attention rule of its user study: near the bar and the torso towards the robot.
# Every camera records 30 empty-scene frames first (the tracker's background model).
# The estimators: skin_tracker (colour only; blobs, people = faces) and face_pose_lsm (head
# yaw, from the tracker's faces).
suite: paper002
description: Paper 002's bartending sequences (skin-colour face and hand tracking of up to four customers, illumination changes), head turning in normal and low light, and the attention rule
scenarios:
  - paper002/bartender_1.yaml
  - paper002/bartender_2.yaml
  - paper002/bartender_3.yaml
  - paper002/bartender_4.yaml
  - paper002/head_turning_normal.yaml
  - paper002/head_turning_low_light.yaml
  - paper002/attention_seeking.yaml
estimators: [skin_tracker, face_pose_lsm]
