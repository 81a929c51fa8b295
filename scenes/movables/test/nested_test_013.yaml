# nested_test_013: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000013: agent_radius=0.170 guards=2 doorway=0.465 guard=0.343
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.32, 0.42); guard1 to (0.05, -0.95)
name: nested_test_013
bounds: [-1.530, -1.173, 1.530, 1.173]
robot: robots/disc_agent_r170.urdf
agent_start: [1.230, 0.321]
object: {name: target, shape: {box: [0.252, 0.252, 0.200]}, start: [1.169, -0.569]}
goal: {center: [-0.989, -0.254], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.878, 0.4]}, pose: [-0.200, 0.734]}
  - {shape: {box: [0.100, 1.003, 0.4]}, pose: [-0.200, -0.671]}
movables:
  - {name: plug, shape: {box: [0.100, 0.405, 0.200]}, start: [-0.200, 0.063]}   # bar
  - {name: guard1, shape: {box: [0.343, 0.343, 0.200]}, start: [0.051, -0.391]}   # box
  - {name: guard2, shape: {box: [0.343, 0.343, 0.200]}, start: [0.051, 0.517]}   # box
