# corridor_test2_019: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000019: agent_radius=0.190 boxes=2 corridor=0.490x1.564
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_019
bounds: [-2.657, -1.555, 2.657, 1.555]
robot: robots/disc_agent_r190.urdf
agent_start: [2.208, 0.247]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [2.062, 1.008]}
goal: {center: [-1.850, -1.082], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.564, 1.310, 0.4]}, pose: [-0.315, -0.900]}
  - {shape: {box: [1.564, 1.310, 0.4]}, pose: [-0.315, 0.900]}
movables:
  - {name: box1, shape: {box: [0.430, 0.430, 0.200]}, start: [-0.003, 0.000]}   # box
  - {name: box2, shape: {box: [0.430, 0.430, 0.200]}, start: [-0.573, 0.000]}   # box
