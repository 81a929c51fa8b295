regrasp_add_test(test_nlp
  SOURCES test_derivatives.cpp test_lgp.cpp test_lgp_tree.cpp test_grid_path.cpp test_trajectory_nlp.cpp
          test_trajectory_nlp_yaw.cpp
  LIBS regrasp::nlp)

# Speed benchmark (not a ctest): median times of use_grasp and solve_lgp on the named scenes.
regrasp_add_benchmark(bench_nlp SOURCES bench_nlp.cpp LIBS regrasp::nlp)
