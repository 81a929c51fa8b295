# corridor_test_015: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000015: agent_radius=0.110 boxes=2 corridor=0.299x1.003
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test_015
bounds: [-2.041, -1.109, 2.041, 1.109]
robot: robots/disc_agent_r110.urdf
agent_start: [1.771, 0.248]
object: {name: target, shape: {cylinder: [0.095, 0.200]}, start: [1.654, -0.492]}
goal: {center: [-1.475, -0.607], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.265, 0.960, 0.4]}, pose: [0.229, -0.629]}
  - {shape: {box: [0.265, 0.959, 0.4]}, pose: [0.229, 0.629]}
  - {shape: {box: [0.200, 0.909, 0.4]}, pose: [-0.003, -0.654]}
  - {shape: {box: [0.200, 0.909, 0.4]}, pose: [-0.003, 0.654]}
  - {shape: {box: [0.538, 0.960, 0.4]}, pose: [-0.372, -0.629]}
  - {shape: {box: [0.538, 0.959, 0.4]}, pose: [-0.372, 0.629]}
movables:
  - {name: box1, shape: {box: [0.196, 0.395, 0.200]}, start: [-0.003, 0.000]}   # box
  - {name: box2, shape: {box: [0.239, 0.239, 0.200]}, start: [-0.304, 0.000]}   # box
