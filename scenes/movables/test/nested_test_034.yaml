# nested_test_034: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000034: agent_radius=0.100 guards=1 doorway=0.305 guard=0.391
# feasible by reference: reference: 2 blocker(s) parked; guard1 to (-0.78, -0.78); plug to (-0.06, -0.74)
name: nested_test_034
bounds: [-1.350, -1.000, 1.350, 1.000]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.116, 0.207]
object: {name: target, shape: {cylinder: [0.069, 0.200]}, start: [-1.114, 0.611]}
goal: {center: [0.845, -0.058], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.830, 0.4]}, pose: [0.100, -0.585]}
  - {shape: {box: [0.100, 0.865, 0.4]}, pose: [0.100, 0.567]}
movables:
  - {name: plug, shape: {box: [0.100, 0.245, 0.200]}, start: [0.100, -0.018]}   # bar
  - {name: guard1, shape: {box: [0.391, 0.391, 0.200]}, start: [-0.176, 0.380]}   # box
