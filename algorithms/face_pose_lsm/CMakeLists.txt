posebench_add_estimator(face_pose_lsm
  face_pose_lsm.cpp
  face_tracker.cpp
  head_sphere.cpp
  lsm.cpp
  USES skin_tracker)
