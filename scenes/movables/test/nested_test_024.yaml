# nested_test_024: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000024: agent_radius=0.120 guards=2 doorway=0.395 guard=0.303
# feasible by reference: reference: 2 blocker(s) parked; plug to (1.10, -0.83); guard1 to (0.67, -0.83)
name: nested_test_024
bounds: [-1.390, -1.038, 1.390, 1.038]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.059, 0.161]
object: {name: target, shape: {box: [0.183, 0.183, 0.200]}, start: [-1.062, -0.245]}
goal: {center: [0.731, 0.432], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.791, 0.4]}, pose: [0.140, 0.642]}
  - {shape: {box: [0.100, 0.889, 0.4]}, pose: [0.140, -0.593]}
movables:
  - {name: plug, shape: {box: [0.100, 0.335, 0.200]}, start: [0.140, 0.049]}   # bar
  - {name: guard1, shape: {box: [0.303, 0.303, 0.200]}, start: [-0.091, -0.350]}   # box
  - {name: guard2, shape: {box: [0.303, 0.303, 0.200]}, start: [-0.091, 0.448]}   # box
