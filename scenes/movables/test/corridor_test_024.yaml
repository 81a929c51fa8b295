# corridor_test_024: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000024: agent_radius=0.180 boxes=1 corridor=0.502x0.710
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test_024
bounds: [-2.196, -1.553, 2.196, 1.553]
robot: robots/disc_agent_r180.urdf
agent_start: [1.621, -0.368]
object: {name: target, shape: {box: [0.308, 0.308, 0.200]}, start: [1.683, 0.575]}
goal: {center: [-1.275, 0.394], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.251, 1.302, 0.4]}, pose: [-0.091, 0.902]}
  - {shape: {box: [0.251, 1.302, 0.4]}, pose: [-0.091, -0.902]}
  - {shape: {box: [0.200, 1.252, 0.4]}, pose: [-0.317, 0.927]}
  - {shape: {box: [0.200, 1.252, 0.4]}, pose: [-0.317, -0.927]}
  - {shape: {box: [0.259, 1.302, 0.4]}, pose: [-0.546, 0.902]}
  - {shape: {box: [0.259, 1.302, 0.4]}, pose: [-0.546, -0.902]}
movables:
  - {name: box1, shape: {box: [0.196, 0.598, 0.200]}, start: [-0.317, 0.000]}   # box
