# The default suite: what `scripts/run.sh` renders. One scenario per kind of test movie the
# papers use, and paper 002's experiments (scenarios/paper002.yaml: four 60 s bartending
# sequences, head turning in two lights, the attention rule): about 6000 frames, some minutes
# on 2 cores and about 18 GB of sequences.
suite: default
description: posebench's default scenarios (one person, Kinect-like RGB-D, fish-eye head) and paper 002's bar and head turning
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
