# nested_test_001: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000001: agent_radius=0.150 guards=1 doorway=0.408 guard=0.380
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.68, -0.86); guard1 to (-0.07, -0.18)
name: nested_test_001
bounds: [-1.450, -1.104, 1.450, 1.104]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.135, -0.824]
object: {name: target, shape: {box: [0.264, 0.264, 0.200]}, start: [-1.164, 0.565]}
goal: {center: [0.763, 0.616], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.081, 0.4]}, pose: [0.200, -0.564]}
  - {shape: {box: [0.100, 0.719, 0.4]}, pose: [0.200, 0.744]}
movables:
  - {name: plug, shape: {box: [0.100, 0.348, 0.200]}, start: [0.200, 0.181]}   # bar
  - {name: guard1, shape: {box: [0.380, 0.380, 0.200]}, start: [-0.070, 0.625]}   # box
