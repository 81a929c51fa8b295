# corridor_test_011: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000011: agent_radius=0.220 boxes=2 corridor=0.651x1.286
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test_011
bounds: [-2.719, -1.857, 2.719, 1.857]
robot: robots/disc_agent_r220.urdf
agent_start: [2.370, 0.551]
object: {name: target, shape: {box: [0.317, 0.317, 0.200]}, start: [2.296, -0.679]}
goal: {center: [-1.511, 0.030], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.151, 1.531, 0.4]}, pose: [0.172, -1.091]}
  - {shape: {box: [0.151, 1.530, 0.4]}, pose: [0.172, 1.091]}
  - {shape: {box: [0.200, 1.481, 0.4]}, pose: [-0.003, -1.116]}
  - {shape: {box: [0.200, 1.481, 0.4]}, pose: [-0.003, 1.116]}
  - {shape: {box: [0.935, 1.531, 0.4]}, pose: [-0.571, -1.091]}
  - {shape: {box: [0.935, 1.530, 0.4]}, pose: [-0.571, 1.091]}
movables:
  - {name: box1, shape: {box: [0.196, 0.747, 0.200]}, start: [-0.003, 0.000]}   # box
  - {name: box2, shape: {box: [0.591, 0.591, 0.200]}, start: [-0.592, 0.000]}   # box
