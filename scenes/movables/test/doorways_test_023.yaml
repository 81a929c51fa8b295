# doorways_test_023: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000023: agent_radius=0.130 doors=1 doorway=0.414 room=1.520x1.934
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_023
bounds: [-1.690, -0.967, 1.690, 0.967]
robot: robots/disc_agent_r130.urdf
agent_start: [1.218, 0.240]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [1.212, -0.321]}
goal: {center: [-0.669, 0.024], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 1.058, 0.4]}, pose: [0.000, 0.438]}
  - {shape: {box: [0.340, 0.362, 0.4]}, pose: [0.000, -0.786]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, -0.116]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, -0.116]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, -0.580]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, -0.580]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.510, 0.200]}, start: [0.000, -0.348]}   # box
