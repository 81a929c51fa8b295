# Map tests: grasp anchors, segmentation and graph invariants, search, the named scenes proved.
regrasp_add_test(test_map
  SOURCES test_grasps.cpp test_grasp_cache.cpp test_map.cpp test_scenes.cpp test_body_grasps.cpp
          test_contact_map.cpp
  LIBS regrasp::map regrasp::core)

# Benchmark of map construction per named scene (not a ctest): build bench_map and run it by hand.
regrasp_add_benchmark(bench_map SOURCES bench_map.cpp LIBS regrasp::map)
add_subdirectory(se2)
