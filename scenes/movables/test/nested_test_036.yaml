# nested_test_036: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000036: agent_radius=0.110 guards=2 doorway=0.353 guard=0.257
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.64, -0.80); guard1 to (0.09, 0.81)
name: nested_test_036
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [1.001, 0.493]
object: {name: target, shape: {box: [0.162, 0.162, 0.200]}, start: [1.035, -0.578]}
goal: {center: [-0.906, 0.194], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.779, 0.4]}, pose: [-0.120, 0.610]}
  - {shape: {box: [0.100, 0.868, 0.4]}, pose: [-0.120, -0.566]}
movables:
  - {name: plug, shape: {box: [0.100, 0.293, 0.200]}, start: [-0.120, 0.044]}   # bar
  - {name: guard1, shape: {box: [0.257, 0.257, 0.200]}, start: [0.089, -0.311]}   # box
  - {name: guard2, shape: {box: [0.257, 0.257, 0.200]}, start: [0.089, 0.399]}   # box
