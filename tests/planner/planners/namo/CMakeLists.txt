regrasp_add_test(test_namo_search SOURCES test_namo_search.cpp LIBS regrasp::planners)
target_include_directories(test_namo_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
regrasp_add_test(test_grid_model SOURCES test_grid_model.cpp LIBS regrasp::planners regrasp::sim)
target_include_directories(test_grid_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
