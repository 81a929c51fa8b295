# corridor_test_032: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000032: agent_radius=0.140 boxes=6 corridor=0.414x3.446
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_032
bounds: [-3.380, -2.249, 3.380, 2.249]
robot: robots/disc_agent_r140.urdf
agent_start: [3.101, 0.952]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [3.016, 0.080]}
goal: {center: [-2.661, 1.603], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.446, 2.042, 0.4]}, pose: [-0.257, 1.228]}
  - {shape: {box: [3.446, 2.042, 0.4]}, pose: [-0.257, -1.228]}
movables:
  - {name: box1, shape: {box: [0.354, 0.354, 0.200]}, start: [1.004, 0.000]}   # box
  - {name: box2, shape: {box: [0.354, 0.354, 0.200]}, start: [0.533, 0.000]}   # box
  - {name: box3, shape: {box: [0.354, 0.354, 0.200]}, start: [0.002, 0.000]}   # box
  - {name: box4, shape: {box: [0.354, 0.354, 0.200]}, start: [-0.551, 0.000]}   # box
  - {name: box5, shape: {box: [0.354, 0.354, 0.200]}, start: [-1.062, 0.000]}   # box
  - {name: box6, shape: {box: [0.354, 0.354, 0.200]}, start: [-1.653, 0.000]}   # box
