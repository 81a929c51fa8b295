# Command-line tests: run the built `regrasp` binary and check exit codes, stderr and outputs.
regrasp_add_test(test_cli SOURCES test_cli.cpp LIBS regrasp::core)
target_compile_definitions(test_cli PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_cli regrasp)
# Maze sets, benchmark runner and tables (helper "bench").
include(bench_tests.cmake)
# The command's hard time limit (a forked child per case).
regrasp_add_test(test_watchdog SOURCES test_watchdog.cpp ${PROJECT_SOURCE_DIR}/experiments/cli/watchdog.cpp LIBS Threads::Threads)
target_include_directories(test_watchdog PRIVATE ${PROJECT_SOURCE_DIR}/experiments)
