regrasp_add_test(test_sim SOURCES replay_test.cpp physics_world_test.cpp yaw_replay_test.cpp box_agent_replay_test.cpp
                 LIBS regrasp::sim)
# `regrasp replay` end to end: runs the built binary.
regrasp_add_test(test_sim_cli SOURCES replay_cli_test.cpp LIBS regrasp::core)
target_compile_definitions(test_sim_cli PRIVATE REGRASP_BIN="$<TARGET_FILE:regrasp>")
add_dependencies(test_sim_cli regrasp)
# Geometry vs physics on the named scenes' plans (plans with RMP first: ~20 s).
regrasp_add_test(test_sim_cross SOURCES crosscheck_test.cpp LIBS regrasp::sim regrasp::planners)
