# nested_test_020: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000020: agent_radius=0.180 guards=1 doorway=0.518 guard=0.302
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.28, 0.46)
name: nested_test_020
bounds: [-1.570, -1.219, 1.570, 1.219]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.252, 0.230]
object: {name: target, shape: {cylinder: [0.136, 0.200]}, start: [-1.181, -0.649]}
goal: {center: [1.097, -0.735], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.018, 0.4]}, pose: [0.200, -0.710]}
  - {shape: {box: [0.100, 0.902, 0.4]}, pose: [0.200, 0.768]}
movables:
  - {name: plug, shape: {box: [0.100, 0.458, 0.200]}, start: [0.200, 0.058]}   # bar
  - {name: guard1, shape: {box: [0.302, 0.302, 0.200]}, start: [-0.031, 0.518]}   # box
