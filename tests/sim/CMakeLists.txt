regrasp_add_test(test_sim SOURCES replay_test.cpp LIBS regrasp::sim)
