# nested_test_019: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000019: agent_radius=0.200 guards=2 doorway=0.519 guard=0.350
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.32, 0.49); guard2 to (-1.33, -0.40)
name: nested_test_019
bounds: [-1.650, -1.260, 1.650, 1.260]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.257, 0.780]
object: {name: target, shape: {box: [0.281, 0.281, 0.200]}, start: [-1.271, -0.785]}
goal: {center: [0.901, 0.525], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.089, 0.4]}, pose: [0.200, -0.715]}
  - {shape: {box: [0.100, 0.911, 0.4]}, pose: [0.200, 0.804]}
movables:
  - {name: plug, shape: {box: [0.100, 0.459, 0.200]}, start: [0.200, 0.089]}   # bar
  - {name: guard1, shape: {box: [0.350, 0.350, 0.200]}, start: [-0.055, 0.573]}   # box
  - {name: guard2, shape: {box: [0.350, 0.350, 0.200]}, start: [-0.055, -0.397]}   # box
