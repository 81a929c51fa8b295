# nested_test2_025: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000029: agent_radius=0.100 guards=1 doorway=0.328 guard=0.354
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.06, 0.77); guard1 to (0.16, -0.58)
name: nested_test2_025
bounds: [-1.350, -1.000, 1.350, 1.000]
robot: robots/disc_agent_r100.urdf
agent_start: [1.082, 0.492]
object: {name: target, shape: {box: [0.205, 0.205, 0.200]}, start: [1.112, -0.259]}
goal: {center: [-0.899, 0.338], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.864, 0.4]}, pose: [-0.100, 0.568]}
  - {shape: {box: [0.100, 0.808, 0.4]}, pose: [-0.100, -0.596]}
movables:
  - {name: plug, shape: {box: [0.100, 0.268, 0.200]}, start: [-0.100, -0.028]}   # bar
  - {name: guard1, shape: {box: [0.354, 0.354, 0.200]}, start: [0.157, -0.419]}   # box
