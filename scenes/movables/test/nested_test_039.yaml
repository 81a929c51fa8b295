# nested_test_039: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000039: agent_radius=0.170 guards=2 doorway=0.489 guard=0.252
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.24, -0.29); guard2 to (0.79, 1.01)
name: nested_test_039
bounds: [-1.530, -1.185, 1.530, 1.185]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.176, -0.440]
object: {name: target, shape: {box: [0.259, 0.259, 0.200]}, start: [-1.200, 0.239]}
goal: {center: [1.035, -0.708], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.875, 0.4]}, pose: [0.200, 0.747]}
  - {shape: {box: [0.100, 1.006, 0.4]}, pose: [0.200, -0.682]}
movables:
  - {name: plug, shape: {box: [0.100, 0.429, 0.200]}, start: [0.200, 0.066]}   # bar
  - {name: guard1, shape: {box: [0.252, 0.252, 0.200]}, start: [-0.006, -0.355]}   # box
  - {name: guard2, shape: {box: [0.252, 0.252, 0.200]}, start: [-0.006, 0.486]}   # box
