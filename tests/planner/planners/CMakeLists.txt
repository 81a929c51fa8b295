regrasp_add_test(test_planners SOURCES test_planners.cpp LIBS regrasp::planners)
