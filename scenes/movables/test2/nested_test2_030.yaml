# nested_test2_030: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000034: agent_radius=0.250 guards=1 doorway=0.627 guard=0.337
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.32, 0.34)
name: nested_test2_030
bounds: [-1.850, -1.414, 1.850, 1.414]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.383, 0.781]
object: {name: target, shape: {box: [0.323, 0.323, 0.200]}, start: [-1.403, -0.598]}
goal: {center: [1.167, -0.797], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.965, 0.4]}, pose: [0.200, -0.931]}
  - {shape: {box: [0.100, 1.235, 0.4]}, pose: [0.200, 0.796]}
movables:
  - {name: plug, shape: {box: [0.100, 0.567, 0.200]}, start: [0.200, -0.135]}   # bar
  - {name: guard1, shape: {box: [0.337, 0.337, 0.200]}, start: [-0.049, 0.397]}   # box
