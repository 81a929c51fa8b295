# SE(2) map tests: the conservative swept check, symmetric turn links, the bar round a corner, the
# 2-DoF regression anchor (same map fingerprint as the 2-D map).
regrasp_add_test(test_se2map
  SOURCES test_se2_map.cpp
  LIBS regrasp::se2map regrasp::core)
# The SE(2) map's search state: Algorithm 3's update and refuted edges.
regrasp_add_test(test_se2state
  SOURCES test_se2_state.cpp
  LIBS regrasp::se2map regrasp::core)
# The SE(2) map of a box or several-shape agent: body grasps, scores against the footprints, turn links.
regrasp_add_test(test_se2bodymap
  SOURCES test_se2_body_map.cpp
  LIBS regrasp::se2map regrasp::core)
