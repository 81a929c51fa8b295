# nested_test_030: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000030: agent_radius=0.140 guards=1 doorway=0.405 guard=0.338
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.66, -0.83)
name: nested_test_030
bounds: [-1.430, -1.083, 1.430, 1.083]
robot: robots/disc_agent_r140.urdf
agent_start: [1.115, -0.409]
object: {name: target, shape: {cylinder: [0.106, 0.200]}, start: [1.055, 0.172]}
goal: {center: [-0.975, 0.024], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.005, 0.4]}, pose: [-0.180, -0.580]}
  - {shape: {box: [0.100, 0.756, 0.4]}, pose: [-0.180, 0.705]}
movables:
  - {name: plug, shape: {box: [0.100, 0.345, 0.200]}, start: [-0.180, 0.125]}   # bar
  - {name: guard1, shape: {box: [0.338, 0.338, 0.200]}, start: [0.069, 0.547]}   # box
