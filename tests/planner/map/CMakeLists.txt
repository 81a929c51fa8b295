# Map tests: grasp anchors, segmentation and graph invariants, search, the named scenes proved.
regrasp_add_test(test_map
  SOURCES test_grasps.cpp test_map.cpp test_scenes.cpp
  LIBS regrasp::map regrasp::core)

# Benchmark of map construction per named scene (not a ctest): build bench_map and run it by hand.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_map bench_map.cpp)
  target_link_libraries(bench_map PRIVATE regrasp::map benchmark::benchmark regrasp::warnings)
  target_compile_definitions(bench_map PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
