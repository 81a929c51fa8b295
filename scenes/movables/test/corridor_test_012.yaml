# corridor_test_012: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000012: agent_radius=0.180 boxes=3 corridor=0.534x1.992
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test_012
bounds: [-2.853, -2.175, 2.853, 2.175]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.135, -1.686]
object: {name: target, shape: {box: [0.345, 0.345, 0.200]}, start: [-2.531, -0.697]}
goal: {center: [2.293, -1.670], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.274, 1.908, 0.4]}, pose: [-0.522, -1.221]}
  - {shape: {box: [0.274, 1.908, 0.4]}, pose: [-0.522, 1.221]}
  - {shape: {box: [0.200, 1.858, 0.4]}, pose: [-0.285, -1.246]}
  - {shape: {box: [0.200, 1.858, 0.4]}, pose: [-0.285, 1.246]}
  - {shape: {box: [1.518, 1.908, 0.4]}, pose: [0.574, -1.221]}
  - {shape: {box: [1.518, 1.908, 0.4]}, pose: [0.574, 1.221]}
movables:
  - {name: box1, shape: {box: [0.196, 0.630, 0.200]}, start: [-0.285, 0.000]}   # box
  - {name: box2, shape: {box: [0.474, 0.474, 0.200]}, start: [0.255, 0.000]}   # box
  - {name: box3, shape: {box: [0.474, 0.474, 0.200]}, start: [0.883, 0.000]}   # box
