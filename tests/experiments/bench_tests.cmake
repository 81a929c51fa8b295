# Tests of regrasp::bench (owned by helper "bench"), included from tests/experiments/CMakeLists.txt.
regrasp_add_test(test_bench_mazes SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_bench_mazes.cpp LIBS regrasp::bench)
