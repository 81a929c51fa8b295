# Tests of regrasp::bench (owned by helper "bench"), included from tests/experiments/CMakeLists.txt.
regrasp_add_test(test_bench_mazes SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_mazes.cpp LIBS regrasp::bench)
regrasp_add_test(test_bench_runner SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_runner.cpp LIBS regrasp::bench)
regrasp_add_test(test_bench_report SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_report.cpp LIBS regrasp::bench)
regrasp_add_test(test_bench_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_cli.cpp LIBS regrasp::bench)
target_compile_definitions(test_bench_cli PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_bench_cli regrasp)
regrasp_add_test(test_bench_families SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_families.cpp LIBS regrasp::bench)
target_compile_definitions(test_bench_families PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_bench_families regrasp)
regrasp_add_test(test_bench_scene_emit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_scene_emit.cpp LIBS regrasp::bench regrasp::core yaml-cpp)
target_compile_definitions(test_bench_scene_emit PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
regrasp_add_test(test_bench_regrasp_reference SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_regrasp_reference.cpp LIBS regrasp::bench)
regrasp_add_test(test_bench_movable_families SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_movable_families.cpp
  LIBS regrasp::bench regrasp::core)
target_compile_definitions(test_bench_movable_families PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_bench_movable_families regrasp)
regrasp_add_test(test_bench_orientation_families SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_orientation_families.cpp
  LIBS regrasp::bench regrasp::core)
target_compile_definitions(test_bench_orientation_families PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_bench_orientation_families regrasp)
regrasp_add_test(test_bench_yawed_families SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_yawed_families.cpp
  LIBS regrasp::bench regrasp::core)
