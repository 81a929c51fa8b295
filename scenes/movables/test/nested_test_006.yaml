# nested_test_006: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000006: agent_radius=0.160 guards=1 doorway=0.462 guard=0.370
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.04, -0.72)
name: nested_test_006
bounds: [-1.490, -1.151, 1.490, 1.151]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.143, 0.831]
object: {name: target, shape: {box: [0.205, 0.205, 0.200]}, start: [-1.125, -0.299]}
goal: {center: [1.012, 0.260], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.883, 0.4]}, pose: [0.200, -0.710]}
  - {shape: {box: [0.100, 0.957, 0.4]}, pose: [0.200, 0.673]}
movables:
  - {name: plug, shape: {box: [0.100, 0.402, 0.200]}, start: [0.200, -0.037]}   # bar
  - {name: guard1, shape: {box: [0.370, 0.370, 0.200]}, start: [-0.065, 0.429]}   # box
