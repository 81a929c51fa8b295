# corridor_dev_007: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 7: agent_radius=0.110 boxes=6 corridor=0.316x2.436
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_dev_007
bounds: [-2.766, -1.846, 2.766, 1.846]
robot: robots/disc_agent_r110.urdf
agent_start: [2.357, -0.653]
object: {name: target, shape: {cylinder: [0.085, 0.200]}, start: [2.201, 1.014]}
goal: {center: [-2.018, -0.340], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.213, 1.688, 0.4]}, pose: [0.963, 1.002]}
  - {shape: {box: [0.213, 1.688, 0.4]}, pose: [0.963, -1.002]}
  - {shape: {box: [0.200, 1.638, 0.4]}, pose: [0.757, 1.027]}
  - {shape: {box: [0.200, 1.638, 0.4]}, pose: [0.757, -1.027]}
  - {shape: {box: [2.023, 1.688, 0.4]}, pose: [-0.354, 1.002]}
  - {shape: {box: [2.023, 1.688, 0.4]}, pose: [-0.354, -1.002]}
movables:
  - {name: box1, shape: {box: [0.196, 0.412, 0.200]}, start: [0.757, 0.000]}   # box
  - {name: box2, shape: {box: [0.256, 0.256, 0.200]}, start: [0.440, 0.000]}   # box
  - {name: box3, shape: {box: [0.256, 0.256, 0.200]}, start: [0.113, 0.000]}   # box
  - {name: box4, shape: {box: [0.256, 0.256, 0.200]}, start: [-0.379, 0.000]}   # box
  - {name: box5, shape: {box: [0.256, 0.256, 0.200]}, start: [-0.725, 0.000]}   # box
  - {name: box6, shape: {box: [0.256, 0.256, 0.200]}, start: [-1.060, 0.000]}   # box
