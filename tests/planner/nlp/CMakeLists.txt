regrasp_add_test(test_nlp
  SOURCES test_derivatives.cpp test_lgp.cpp test_grid_path.cpp
  LIBS regrasp::nlp)

# Speed benchmark (not a ctest): median times of use_grasp and solve_lgp on the named scenes.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_nlp bench_nlp.cpp)
  target_link_libraries(bench_nlp PRIVATE regrasp::nlp benchmark::benchmark regrasp::warnings)
  target_compile_definitions(bench_nlp PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
