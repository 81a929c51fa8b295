# nested_test2_023: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000027: agent_radius=0.250 guards=1 doorway=0.621 guard=0.265
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.24, -0.50)
name: nested_test2_023
bounds: [-1.850, -1.411, 1.850, 1.411]
robot: robots/disc_agent_r250.urdf
agent_start: [1.350, -0.762]
object: {name: target, shape: {box: [0.394, 0.394, 0.200]}, start: [1.318, 0.746]}
goal: {center: [-0.815, -0.630], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.083, 0.4]}, pose: [-0.200, 0.869]}
  - {shape: {box: [0.100, 1.118, 0.4]}, pose: [-0.200, -0.852]}
movables:
  - {name: plug, shape: {box: [0.100, 0.561, 0.200]}, start: [-0.200, 0.018]}   # bar
  - {name: guard1, shape: {box: [0.265, 0.265, 0.200]}, start: [0.012, -0.475]}   # box
