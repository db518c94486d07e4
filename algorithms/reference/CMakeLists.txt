# The reference estimators: honest baselines that see observations only (Eigen + OpenCV via
# posebench_common; never sim/).
add_library(posebench_reference
  person_points.cpp
  torso_pca.cpp
  floor_centroid.cpp
)
target_link_libraries(posebench_reference PUBLIC posebench_common)
