# nested_test_003: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000003: agent_radius=0.140 guards=2 doorway=0.416 guard=0.388
# feasible by reference: reference: 2 blocker(s) parked; plug to (-1.26, 0.91); guard2 to (0.09, 0.76)
name: nested_test_003
bounds: [-1.430, -1.088, 1.430, 1.088]
robot: robots/disc_agent_r140.urdf
agent_start: [1.107, -0.093]
object: {name: target, shape: {box: [0.281, 0.281, 0.200]}, start: [1.132, 0.364]}
goal: {center: [-0.817, -0.120], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.970, 0.4]}, pose: [-0.180, 0.603]}
  - {shape: {box: [0.100, 0.790, 0.4]}, pose: [-0.180, -0.693]}
movables:
  - {name: plug, shape: {box: [0.100, 0.356, 0.200]}, start: [-0.180, -0.090]}   # bar
  - {name: guard1, shape: {box: [0.388, 0.388, 0.200]}, start: [0.094, -0.542]}   # box
  - {name: guard2, shape: {box: [0.388, 0.388, 0.200]}, start: [0.094, 0.362]}   # box
