# libFuzzer targets for the parsers of what a user or another program hands posebench: scenario
# and suite files, BVH, estimates files, run folders and baselines. clang only; configured by the
# "fuzz" preset (CMakePresets.json: -fsanitize=fuzzer-no-link,address,undefined on everything)
# and run by scripts/fuzz.sh. No target needs a GL context.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POSEBENCH_BUILD_FUZZERS needs clang (libFuzzer); use `cmake --preset fuzz`")
endif()

# Only the sources the parsers need, not posebench_sim and posebench_bench whole: the renderer,
# scene and report would double the build (CI builds this) and need nothing fuzzed here. When a
# parser starts to use another file, the link names the missing symbol: add its source here.
set(POSEBENCH_FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/sim/data_root.cpp
  ${PROJECT_SOURCE_DIR}/sim/json_text.cpp
  ${PROJECT_SOURCE_DIR}/sim/text_file.cpp
  ${PROJECT_SOURCE_DIR}/sim/motion/bvh.cpp
  ${PROJECT_SOURCE_DIR}/sim/motion/bvh_joint_map.cpp
  ${PROJECT_SOURCE_DIR}/sim/motion/motion.cpp
  ${PROJECT_SOURCE_DIR}/sim/scenario/scenario.cpp
  ${PROJECT_SOURCE_DIR}/sim/scenario/yaml_checked.cpp
  # A camera's detectors: their options are parsed and checked with the scenario.
  ${PROJECT_SOURCE_DIR}/sim/sensors/kinect_skeleton.cpp
  ${PROJECT_SOURCE_DIR}/sim/sensors/openpose_body25.cpp
  ${PROJECT_SOURCE_DIR}/sim/sensors/detector_input.cpp
  ${PROJECT_SOURCE_DIR}/sim/ground_truth.cpp
  ${PROJECT_SOURCE_DIR}/sim/sequence/json_fields.cpp
  ${PROJECT_SOURCE_DIR}/sim/sequence/ground_truth_json.cpp
  ${PROJECT_SOURCE_DIR}/sim/sequence/staged_folder.cpp
  ${PROJECT_SOURCE_DIR}/sim/sequence/detections_json.cpp
  ${PROJECT_SOURCE_DIR}/bench/check.cpp
  ${PROJECT_SOURCE_DIR}/bench/estimate_json.cpp
  ${PROJECT_SOURCE_DIR}/bench/registry.cpp
  ${PROJECT_SOURCE_DIR}/bench/run_folder.cpp
  ${PROJECT_SOURCE_DIR}/bench/suite_config.cpp
)
add_library(posebench_fuzz_parsers STATIC ${POSEBENCH_FUZZ_SOURCES})
target_link_libraries(posebench_fuzz_parsers
  PUBLIC posebench_common posebench_reference yaml-cpp nlohmann_json::nlohmann_json)

set(POSEBENCH_FUZZ_TARGETS scenario bvh estimates run_folder detections)
foreach(name IN LISTS POSEBENCH_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE posebench_fuzz_parsers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND POSEBENCH_FUZZ_EXECUTABLES fuzz_${name})
endforeach()

# The seeds that exist only as code (the tests' BVH rigs, an estimates file with every output).
add_executable(fuzz_write_seeds write_seeds.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE posebench_fuzz_parsers)

add_custom_target(fuzzers DEPENDS ${POSEBENCH_FUZZ_EXECUTABLES} fuzz_write_seeds)
