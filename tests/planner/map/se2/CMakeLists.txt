# SE(2) map tests: the conservative swept check, symmetric turn links, the bar round a corner, the
# 2-DoF regression anchor (same map fingerprint as the 2-D map).
regrasp_add_test(test_se2map
  SOURCES test_se2_map.cpp
  LIBS regrasp::se2map regrasp::core)
