# corridor_test_009: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000009: agent_radius=0.210 boxes=4 corridor=0.548x2.852
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_009
bounds: [-3.410, -2.270, 3.410, 2.270]
robot: robots/disc_agent_r210.urdf
agent_start: [3.018, -0.229]
object: {name: target, shape: {box: [0.260, 0.260, 0.200]}, start: [2.764, 0.796]}
goal: {center: [-2.728, -0.501], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.852, 1.996, 0.4]}, pose: [-0.344, 1.272]}
  - {shape: {box: [2.852, 1.996, 0.4]}, pose: [-0.344, -1.272]}
movables:
  - {name: box1, shape: {box: [0.488, 0.488, 0.200]}, start: [0.655, 0.000]}   # box
  - {name: box2, shape: {box: [0.488, 0.488, 0.200]}, start: [-0.049, 0.000]}   # box
  - {name: box3, shape: {box: [0.488, 0.488, 0.200]}, start: [-0.624, 0.000]}   # box
  - {name: box4, shape: {box: [0.488, 0.488, 0.200]}, start: [-1.258, 0.000]}   # box
