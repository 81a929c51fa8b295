# corridor_test2_009: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000009: agent_radius=0.180 boxes=3 corridor=0.468x1.735
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_009
bounds: [-2.692, -2.010, 2.692, 2.010]
robot: robots/disc_agent_r180.urdf
agent_start: [2.046, 0.723]
object: {name: target, shape: {box: [0.213, 0.213, 0.200]}, start: [2.072, 1.144]}
goal: {center: [-1.778, 0.346], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.205, 1.776, 0.4]}, pose: [0.461, -1.122]}
  - {shape: {box: [0.205, 1.776, 0.4]}, pose: [0.461, 1.122]}
  - {shape: {box: [0.200, 1.726, 0.4]}, pose: [0.258, -1.147]}
  - {shape: {box: [0.200, 1.726, 0.4]}, pose: [0.258, 1.147]}
  - {shape: {box: [1.330, 1.776, 0.4]}, pose: [-0.507, -1.122]}
  - {shape: {box: [1.330, 1.776, 0.4]}, pose: [-0.507, 1.122]}
movables:
  - {name: box1, shape: {box: [0.196, 0.564, 0.200]}, start: [0.259, 0.000]}   # box
  - {name: box2, shape: {box: [0.408, 0.408, 0.200]}, start: [-0.215, 0.000]}   # box
  - {name: box3, shape: {box: [0.408, 0.408, 0.200]}, start: [-0.749, 0.000]}   # box
