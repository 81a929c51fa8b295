regrasp_add_test(test_planners SOURCES test_planners.cpp LIBS regrasp::planners)
regrasp_add_test(test_object_reachability SOURCES test_object_reachability.cpp LIBS regrasp::planners)
regrasp_add_test(test_planner_util SOURCES test_planner_util.cpp LIBS regrasp::planners)
