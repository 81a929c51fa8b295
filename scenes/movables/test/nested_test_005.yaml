# nested_test_005: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000005: agent_radius=0.220 guards=2 doorway=0.565 guard=0.380
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.36, -0.45); guard2 to (-0.07, 0.91)
name: nested_test_005
bounds: [-1.730, -1.323, 1.730, 1.323]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.327, -0.206]
object: {name: target, shape: {box: [0.260, 0.260, 0.200]}, start: [-1.341, 0.450]}
goal: {center: [0.844, 0.859], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.093, 0.4]}, pose: [0.200, 0.776]}
  - {shape: {box: [0.100, 0.988, 0.4]}, pose: [0.200, -0.829]}
movables:
  - {name: plug, shape: {box: [0.100, 0.505, 0.200]}, start: [0.200, -0.052]}   # bar
  - {name: guard1, shape: {box: [0.380, 0.380, 0.200]}, start: [-0.070, -0.575]}   # box
  - {name: guard2, shape: {box: [0.380, 0.380, 0.200]}, start: [-0.070, 0.470]}   # box
