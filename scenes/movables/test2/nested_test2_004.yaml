# nested_test2_004: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000006: agent_radius=0.180 guards=1 doorway=0.461 guard=0.320
# feasible by reference: reference: 2 blocker(s) parked; plug to (-1.40, 0.99); guard1 to (-0.84, 0.94)
name: nested_test2_004
bounds: [-1.570, -1.191, 1.570, 1.191]
robot: robots/disc_agent_r180.urdf
agent_start: [1.155, 0.594]
object: {name: target, shape: {box: [0.282, 0.282, 0.200]}, start: [1.210, -0.355]}
goal: {center: [-0.764, -0.515], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.054, 0.4]}, pose: [-0.200, 0.664]}
  - {shape: {box: [0.100, 0.866, 0.4]}, pose: [-0.200, -0.757]}
movables:
  - {name: plug, shape: {box: [0.100, 0.401, 0.200]}, start: [-0.200, -0.094]}   # bar
  - {name: guard1, shape: {box: [0.320, 0.320, 0.200]}, start: [0.040, -0.535]}   # box
