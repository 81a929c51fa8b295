# corridor_test2_032: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000032: agent_radius=0.130 boxes=5 corridor=0.336x2.450
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_032
bounds: [-2.823, -1.956, 2.823, 1.956]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.459, 1.444]
object: {name: target, shape: {box: [0.150, 0.150, 0.200]}, start: [-2.528, -0.284]}
goal: {center: [2.122, -0.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.450, 1.788, 0.4]}, pose: [0.198, 1.062]}
  - {shape: {box: [2.450, 1.788, 0.4]}, pose: [0.198, -1.062]}
movables:
  - {name: box1, shape: {box: [0.276, 0.276, 0.200]}, start: [-0.669, 0.000]}   # box
  - {name: box2, shape: {box: [0.276, 0.276, 0.200]}, start: [-0.224, 0.000]}   # box
  - {name: box3, shape: {box: [0.276, 0.276, 0.200]}, start: [0.259, 0.000]}   # box
  - {name: box4, shape: {box: [0.276, 0.276, 0.200]}, start: [0.710, 0.000]}   # box
  - {name: box5, shape: {box: [0.276, 0.276, 0.200]}, start: [1.091, 0.000]}   # box
