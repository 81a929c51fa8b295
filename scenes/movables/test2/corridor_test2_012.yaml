# corridor_test2_012: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000012: agent_radius=0.170 boxes=4 corridor=0.443x2.308
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_012
bounds: [-2.926, -1.928, 2.926, 1.928]
robot: robots/disc_agent_r170.urdf
agent_start: [2.628, 0.186]
object: {name: target, shape: {cylinder: [0.109, 0.200]}, start: [2.349, -1.572]}
goal: {center: [-2.282, 0.342], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.308, 1.706, 0.4]}, pose: [-0.292, -1.074]}
  - {shape: {box: [2.308, 1.706, 0.4]}, pose: [-0.292, 1.075]}
movables:
  - {name: box1, shape: {box: [0.383, 0.383, 0.200]}, start: [0.522, 0.000]}   # box
  - {name: box2, shape: {box: [0.383, 0.383, 0.200]}, start: [0.002, 0.000]}   # box
  - {name: box3, shape: {box: [0.383, 0.383, 0.200]}, start: [-0.498, 0.000]}   # box
  - {name: box4, shape: {box: [0.383, 0.383, 0.200]}, start: [-1.023, 0.000]}   # box
