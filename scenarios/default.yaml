# The default suite: what `scripts/run.sh` renders. One scenario per kind of test movie the
# papers use, paper 002's experiments (scenarios/paper002.yaml: four 60 s bartending
# sequences, head turning in two lights, the attention rule) and paper 000's
# (scenarios/paper000.yaml: the six Table 1 test cases, two and four users, a start
# mid-motion): about 12700 frames, some minutes on 2 cores.
suite: default
description: posebench's default scenarios (one person, Kinect-like RGB-D, fish-eye head), paper 002's bar and head turning and paper 000's torso test cases
scenarios:
  - wave_kinect.yaml
  - walk_fisheye.yaml
  - turn_in_place.yaml
  - presenter_poser.yaml
  - mocap_walk.yaml
  - living_room.yaml
  - paper002/bartender_1.yaml
  - paper002/bartender_2.yaml
  - paper002/bartender_3.yaml
  - paper002/bartender_4.yaml
  - paper002/head_turning_normal.yaml
  - paper002/head_turning_low_light.yaml
  - paper002/attention_seeking.yaml
  - paper000/test_case_1.yaml
  - paper000/test_case_2.yaml
  - paper000/test_case_3.yaml
  - paper000/test_case_4.yaml
  - paper000/test_case_5.yaml
  - paper000/test_case_6.yaml
  - paper000/two_users.yaml
  - paper000/four_users.yaml
  - paper000/mid_motion.yaml
