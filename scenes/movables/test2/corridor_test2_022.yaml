# corridor_test2_022: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000022: agent_radius=0.110 boxes=5 corridor=0.323x2.430
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_022
bounds: [-2.767, -1.871, 2.767, 1.871]
robot: robots/disc_agent_r110.urdf
agent_start: [2.495, -0.902]
object: {name: target, shape: {box: [0.177, 0.177, 0.200]}, start: [2.288, 1.170]}
goal: {center: [-2.077, -0.418], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.430, 1.710, 0.4]}, pose: [-0.151, -1.016]}
  - {shape: {box: [2.430, 1.708, 0.4]}, pose: [-0.151, 1.016]}
movables:
  - {name: box1, shape: {box: [0.263, 0.263, 0.200]}, start: [0.692, 0.000]}   # box
  - {name: box2, shape: {box: [0.263, 0.263, 0.200]}, start: [0.280, 0.000]}   # box
  - {name: box3, shape: {box: [0.263, 0.263, 0.200]}, start: [-0.145, 0.000]}   # box
  - {name: box4, shape: {box: [0.263, 0.263, 0.200]}, start: [-0.519, 0.000]}   # box
  - {name: box5, shape: {box: [0.263, 0.263, 0.200]}, start: [-0.956, 0.000]}   # box
