# nested_test_004: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000004: agent_radius=0.220 guards=2 doorway=0.589 guard=0.306
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.28, 0.61); guard1 to (-0.03, -0.77)
name: nested_test_004
bounds: [-1.730, -1.335, 1.730, 1.335]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.319, 0.498]
object: {name: target, shape: {box: [0.333, 0.333, 0.200]}, start: [-1.360, -0.335]}
goal: {center: [0.742, -0.811], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.873, 0.4]}, pose: [0.200, 0.898]}
  - {shape: {box: [0.100, 1.207, 0.4]}, pose: [0.200, -0.731]}
movables:
  - {name: plug, shape: {box: [0.100, 0.529, 0.200]}, start: [0.200, 0.167]}   # bar
  - {name: guard1, shape: {box: [0.306, 0.306, 0.200]}, start: [-0.033, -0.331]}   # box
  - {name: guard2, shape: {box: [0.306, 0.306, 0.200]}, start: [-0.033, 0.665]}   # box
