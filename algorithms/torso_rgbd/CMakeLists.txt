posebench_add_estimator(torso_rgbd
  arm_chain.cpp
  camera_rays.cpp
  primitives.cpp
  shoulder_filter.cpp
  shoulders.cpp
  silhouette.cpp
  torso_rgbd.cpp
  USES skin_tracker)
