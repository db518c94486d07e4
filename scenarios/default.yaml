# The default suite: what `scripts/run.sh` renders. One scenario per kind of test movie the
# papers use; short enough to render in about a minute on 2 cores.
suite: default
description: posebench's default scenarios (one person, Kinect-like RGB-D, fish-eye head)
scenarios:
  - wave_kinect.yaml
  - walk_fisheye.yaml
  - turn_in_place.yaml
  - presenter_poser.yaml
  - mocap_walk.yaml
  - living_room.yaml
