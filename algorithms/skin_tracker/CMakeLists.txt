posebench_add_estimator(skin_tracker
  background_model.cpp
  blob_classifier.cpp
  blob_tracker.cpp
  colour_classes.cpp
  skin_colour.cpp
  skin_tracker.cpp)
