add_library(posebench_common
  common/camera.cpp
  common/skeleton.cpp
  common/rotation.cpp
  common/anthropometry.cpp
  common/estimator.cpp
  common/option_fields.cpp
  common/nearest_names.cpp
  common/person_segmenter.cpp
  common/detections.cpp
)
target_include_directories(posebench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(posebench_common PUBLIC Eigen3::Eigen ${OpenCV_LIBS})
target_include_directories(posebench_common SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# One estimator per folder (algorithms/NAME/, README.md): its CMakeLists.txt calls
# posebench_add_estimator(NAME SOURCES... [USES OTHER...]) and gets the library posebench_NAME,
# which links posebench_common and nothing of sim/ or bench/. USES declares the estimators
# whose libraries it builds on (face_pose_lsm takes its faces from skin_tracker): it links
# posebench_OTHER, and RegistryTest lets its folder include algorithms/OTHER/. Every folder
# with a CMakeLists.txt is added here, and posebench_estimators links them all for the bench.
function(posebench_add_estimator name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "USES")
  add_library(posebench_${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(posebench_${name} PUBLIC posebench_common)
  foreach(used IN LISTS ARG_USES)
    target_link_libraries(posebench_${name} PUBLIC posebench_${used})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY POSEBENCH_ESTIMATORS ${name})
endfunction()

file(GLOB POSEBENCH_ALGORITHM_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS POSEBENCH_ALGORITHM_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_library(posebench_estimators INTERFACE)
get_property(POSEBENCH_ESTIMATOR_NAMES GLOBAL PROPERTY POSEBENCH_ESTIMATORS)
foreach(name IN LISTS POSEBENCH_ESTIMATOR_NAMES)
  target_link_libraries(posebench_estimators INTERFACE posebench_${name})
endforeach()
# The estimators' library before they had a folder each; fuzz/CMakeLists.txt links it by name.
add_library(posebench_reference ALIAS posebench_estimators)
