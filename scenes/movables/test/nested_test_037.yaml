# nested_test_037: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000037: agent_radius=0.180 guards=2 doorway=0.486 guard=0.327
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.32, -0.47); guard1 to (-0.08, 0.66)
name: nested_test_037
bounds: [-1.570, -1.203, 1.570, 1.203]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.148, -0.680]
object: {name: target, shape: {box: [0.313, 0.313, 0.200]}, start: [-1.187, 0.260]}
goal: {center: [1.092, -0.204], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.886, 0.4]}, pose: [0.200, -0.760]}
  - {shape: {box: [0.100, 1.034, 0.4]}, pose: [0.200, 0.686]}
movables:
  - {name: plug, shape: {box: [0.100, 0.426, 0.200]}, start: [0.200, -0.074]}   # bar
  - {name: guard1, shape: {box: [0.327, 0.327, 0.200]}, start: [-0.043, 0.383]}   # box
  - {name: guard2, shape: {box: [0.327, 0.327, 0.200]}, start: [-0.043, -0.530]}   # box
