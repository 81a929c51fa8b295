# corridor_test2_005: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000005: agent_radius=0.120 boxes=3 corridor=0.349x1.817
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_005
bounds: [-2.493, -1.593, 2.493, 1.593]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.150, 0.552]
object: {name: target, shape: {box: [0.209, 0.209, 0.200]}, start: [-2.204, 1.230]}
goal: {center: [1.852, -0.129], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.817, 1.418, 0.4]}, pose: [0.184, 0.883]}
  - {shape: {box: [1.817, 1.417, 0.4]}, pose: [0.184, -0.884]}
movables:
  - {name: box1, shape: {box: [0.289, 0.289, 0.200]}, start: [-0.369, -0.000]}   # box
  - {name: box2, shape: {box: [0.289, 0.289, 0.200]}, start: [0.085, -0.000]}   # box
  - {name: box3, shape: {box: [0.289, 0.289, 0.200]}, start: [0.615, -0.000]}   # box
