file(GLOB POSEBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
list(FILTER POSEBENCH_BENCH_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(posebench_bench ${POSEBENCH_BENCH_SOURCES})
target_link_libraries(posebench_bench PUBLIC posebench_sim posebench_common posebench_estimators)

add_executable(posebench main.cpp)
target_link_libraries(posebench PRIVATE posebench_bench)

# Offline training tools: their output is committed (each says the command that made it).
# posebench_skin_prior: paper 002's skin prior, algorithms/skin_tracker/skin_prior_table.inc.
add_executable(posebench_skin_prior tools/skin_prior.cpp)
target_link_libraries(posebench_skin_prior PRIVATE posebench_sim)
# posebench_object_colours: paper 002's object colour classes, algorithms/skin_tracker/object_colour_table.inc.
add_executable(posebench_object_colours tools/object_colours.cpp)
target_link_libraries(posebench_object_colours PRIVATE posebench_sim posebench_skin_tracker)

if(POSEBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB POSEBENCH_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  if(POSEBENCH_MICRO_SOURCES)
    add_executable(posebench_micro ${POSEBENCH_MICRO_SOURCES})
    target_link_libraries(posebench_micro PRIVATE posebench_bench benchmark::benchmark)
  endif()
endif()
