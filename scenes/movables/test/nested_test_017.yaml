# nested_test_017: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000017: agent_radius=0.240 guards=2 doorway=0.591 guard=0.333
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.32, -0.46); guard2 to (-0.13, 0.69)
name: nested_test_017
bounds: [-1.810, -1.376, 1.810, 1.376]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.343, -0.819]
object: {name: target, shape: {box: [0.330, 0.330, 0.200]}, start: [-1.382, 0.224]}
goal: {center: [0.905, 0.573], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.062, 0.4]}, pose: [0.200, 0.844]}
  - {shape: {box: [0.100, 1.097, 0.4]}, pose: [0.200, -0.827]}
movables:
  - {name: plug, shape: {box: [0.100, 0.531, 0.200]}, start: [0.200, 0.017]}   # bar
  - {name: guard1, shape: {box: [0.333, 0.333, 0.200]}, start: [-0.047, -0.495]}   # box
  - {name: guard2, shape: {box: [0.333, 0.333, 0.200]}, start: [-0.047, 0.529]}   # box
