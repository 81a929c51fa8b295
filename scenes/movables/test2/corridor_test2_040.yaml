# corridor_test2_040: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000040: agent_radius=0.220 boxes=2 corridor=0.600x1.353
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_040
bounds: [-2.727, -1.780, 2.727, 1.780]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.294, -0.645]
object: {name: target, shape: {cylinder: [0.209, 0.200]}, start: [-1.968, 0.374]}
goal: {center: [1.930, -1.308], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.226, 1.480, 0.4]}, pose: [-0.194, -1.040]}
  - {shape: {box: [0.226, 1.480, 0.4]}, pose: [-0.194, 1.040]}
  - {shape: {box: [0.200, 1.430, 0.4]}, pose: [0.019, -1.065]}
  - {shape: {box: [0.200, 1.430, 0.4]}, pose: [0.019, 1.065]}
  - {shape: {box: [0.927, 1.480, 0.4]}, pose: [0.583, -1.040]}
  - {shape: {box: [0.927, 1.480, 0.4]}, pose: [0.583, 1.040]}
movables:
  - {name: box1, shape: {box: [0.196, 0.696, 0.200]}, start: [0.019, 0.000]}   # box
  - {name: box2, shape: {box: [0.540, 0.540, 0.200]}, start: [0.552, 0.000]}   # box
