# nested_test_021: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000021: agent_radius=0.210 guards=2 doorway=0.557 guard=0.369
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.36, -0.27); guard2 to (-0.62, -0.76)
name: nested_test_021
bounds: [-1.690, -1.299, 1.690, 1.299]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.289, -0.333]
object: {name: target, shape: {box: [0.329, 0.329, 0.200]}, start: [-1.273, 0.809]}
goal: {center: [1.063, -0.661], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.889, 0.4]}, pose: [0.200, 0.854]}
  - {shape: {box: [0.100, 1.151, 0.4]}, pose: [0.200, -0.723]}
movables:
  - {name: plug, shape: {box: [0.100, 0.497, 0.200]}, start: [0.200, 0.131]}   # bar
  - {name: guard1, shape: {box: [0.369, 0.369, 0.200]}, start: [-0.064, -0.383]}   # box
  - {name: guard2, shape: {box: [0.369, 0.369, 0.200]}, start: [-0.064, 0.644]}   # box
