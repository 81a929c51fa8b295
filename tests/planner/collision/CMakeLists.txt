# Collision tests: planar geometry, the Bullet collision world and the ESDF, against analytic answers.
regrasp_add_test(test_collision
  SOURCES test_geometry.cpp test_collision_world.cpp test_esdf.cpp test_movables_world.cpp
          test_turned_object.cpp test_agent_body.cpp
  LIBS regrasp::collision)

# Micro-benchmark of the queries (not a ctest): build target bench_collision and run it by hand.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_collision bench_collision.cpp)
  target_link_libraries(bench_collision PRIVATE regrasp::collision benchmark::benchmark regrasp::warnings)
endif()
