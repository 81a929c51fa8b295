# nested_test_031: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000031: agent_radius=0.130 guards=1 doorway=0.363 guard=0.335
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.60, -0.87); guard1 to (-0.09, -0.43)
name: nested_test_031
bounds: [-1.410, -1.042, 1.410, 1.042]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.071, 0.701]
object: {name: target, shape: {cylinder: [0.107, 0.200]}, start: [-1.129, -0.097]}
goal: {center: [0.815, 0.177], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.771, 0.4]}, pose: [0.160, 0.656]}
  - {shape: {box: [0.100, 0.949, 0.4]}, pose: [0.160, -0.567]}
movables:
  - {name: plug, shape: {box: [0.100, 0.303, 0.200]}, start: [0.160, 0.089]}   # bar
  - {name: guard1, shape: {box: [0.335, 0.335, 0.200]}, start: [-0.087, -0.311]}   # box
