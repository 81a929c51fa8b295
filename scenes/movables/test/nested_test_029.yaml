# nested_test_029: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000029: agent_radius=0.180 guards=2 doorway=0.467 guard=0.357
# feasible by reference: reference: 2 blocker(s) parked; guard2 to (0.66, 1.00); plug to (0.92, 0.95)
name: nested_test_029
bounds: [-1.570, -1.194, 1.570, 1.194]
robot: robots/disc_agent_r180.urdf
agent_start: [1.225, -0.865]
object: {name: target, shape: {cylinder: [0.127, 0.200]}, start: [1.203, -0.239]}
goal: {center: [-0.821, -0.525], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.905, 0.4]}, pose: [-0.200, -0.741]}
  - {shape: {box: [0.100, 1.014, 0.4]}, pose: [-0.200, 0.686]}
movables:
  - {name: plug, shape: {box: [0.100, 0.407, 0.200]}, start: [-0.200, -0.054]}   # bar
  - {name: guard1, shape: {box: [0.357, 0.357, 0.200]}, start: [0.058, 0.408]}   # box
  - {name: guard2, shape: {box: [0.357, 0.357, 0.200]}, start: [0.058, -0.517]}   # box
