# corridor_test2_025: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000025: agent_radius=0.250 boxes=1 corridor=0.736x0.707
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_025
bounds: [-2.592, -2.044, 2.592, 2.044]
robot: robots/disc_agent_r250.urdf
agent_start: [1.963, -1.567]
object: {name: target, shape: {cylinder: [0.236, 0.200]}, start: [2.098, -0.802]}
goal: {center: [-1.357, -0.152], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.173, 1.676, 0.4]}, pose: [-0.171, 1.206]}
  - {shape: {box: [0.173, 1.676, 0.4]}, pose: [-0.171, -1.206]}
  - {shape: {box: [0.200, 1.626, 0.4]}, pose: [-0.358, 1.231]}
  - {shape: {box: [0.200, 1.626, 0.4]}, pose: [-0.358, -1.231]}
  - {shape: {box: [0.334, 1.676, 0.4]}, pose: [-0.625, 1.206]}
  - {shape: {box: [0.334, 1.676, 0.4]}, pose: [-0.625, -1.206]}
movables:
  - {name: box1, shape: {box: [0.196, 0.832, 0.200]}, start: [-0.357, 0.000]}   # box
