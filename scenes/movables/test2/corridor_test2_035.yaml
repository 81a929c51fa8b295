# corridor_test2_035: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000035: agent_radius=0.220 boxes=3 corridor=0.616x2.463
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_035
bounds: [-3.290, -2.460, 3.290, 2.460]
robot: robots/disc_agent_r220.urdf
agent_start: [2.615, 1.069]
object: {name: target, shape: {box: [0.429, 0.429, 0.200]}, start: [2.849, -0.383]}
goal: {center: [-2.666, -0.510], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.463, 2.152, 0.4]}, pose: [-0.378, 1.384]}
  - {shape: {box: [2.463, 2.152, 0.4]}, pose: [-0.378, -1.384]}
movables:
  - {name: box1, shape: {box: [0.556, 0.556, 0.200]}, start: [0.307, 0.000]}   # box
  - {name: box2, shape: {box: [0.556, 0.556, 0.200]}, start: [-0.351, 0.000]}   # box
  - {name: box3, shape: {box: [0.556, 0.556, 0.200]}, start: [-1.018, 0.000]}   # box
