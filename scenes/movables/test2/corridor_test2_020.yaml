# corridor_test2_020: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000020: agent_radius=0.130 boxes=4 corridor=0.363x1.944
# INFEASIBLE by construction: box4 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_020
bounds: [-2.584, -1.648, 2.584, 1.648]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.059, -0.935]
object: {name: target, shape: {cylinder: [0.089, 0.200]}, start: [-1.874, 0.652]}
goal: {center: [2.029, -0.814], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.408, 1.466, 0.4]}, pose: [-0.056, -0.914]}
  - {shape: {box: [1.408, 1.466, 0.4]}, pose: [-0.056, 0.915]}
  - {shape: {box: [0.200, 1.416, 0.4]}, pose: [0.748, -0.939]}
  - {shape: {box: [0.200, 1.415, 0.4]}, pose: [0.748, 0.940]}
  - {shape: {box: [0.336, 1.466, 0.4]}, pose: [1.016, -0.914]}
  - {shape: {box: [0.336, 1.466, 0.4]}, pose: [1.016, 0.915]}
movables:
  - {name: box1, shape: {box: [0.303, 0.303, 0.200]}, start: [-0.482, 0.000]}   # box
  - {name: box2, shape: {box: [0.303, 0.303, 0.200]}, start: [-0.024, 0.000]}   # box
  - {name: box3, shape: {box: [0.303, 0.303, 0.200]}, start: [0.361, 0.000]}   # box
  - {name: box4, shape: {box: [0.196, 0.459, 0.200]}, start: [0.748, 0.000]}   # box
