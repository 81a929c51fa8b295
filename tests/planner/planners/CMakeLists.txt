regrasp_add_test(test_planners SOURCES test_planners.cpp LIBS regrasp::planners)
regrasp_add_test(test_object_reachability SOURCES test_object_reachability.cpp LIBS regrasp::planners)
regrasp_add_test(test_planner_util SOURCES test_planner_util.cpp LIBS regrasp::planners)
regrasp_add_test(test_rmp_variants SOURCES test_rmp_variants.cpp LIBS regrasp::planners)

# Tight time-limit figures (not a ctest; the tests assert only generous margins): build bench_planners
# and run it by hand on an idle machine.
regrasp_add_benchmark(bench_planners SOURCES bench_planners.cpp LIBS regrasp::planners)
regrasp_add_test(test_blockers SOURCES test_blockers.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_validation SOURCES test_validation.cpp LIBS regrasp::planners)
regrasp_add_test(test_shortcut SOURCES test_shortcut.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_escape SOURCES test_escape.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_goals SOURCES test_goals.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_turning SOURCES test_turning.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_rai_turning SOURCES test_rai_turning.cpp LIBS regrasp::planners regrasp::sim)
regrasp_add_test(test_se2_refine SOURCES test_se2_refine.cpp LIBS regrasp::planners regrasp::sim)
add_subdirectory(namo)
regrasp_add_test(test_contact SOURCES test_contact.cpp LIBS regrasp::planners regrasp::sim)
