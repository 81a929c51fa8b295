# corridor_test_030: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000030: agent_radius=0.110 boxes=3 corridor=0.310x1.536
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_030
bounds: [-2.313, -1.475, 2.313, 1.475]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.854, -1.131]
object: {name: target, shape: {box: [0.135, 0.135, 0.200]}, start: [-1.747, 0.013]}
goal: {center: [1.388, 0.561], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.536, 1.320, 0.4]}, pose: [0.145, -0.815]}
  - {shape: {box: [1.536, 1.320, 0.4]}, pose: [0.145, 0.815]}
movables:
  - {name: box1, shape: {box: [0.250, 0.250, 0.200]}, start: [-0.301, 0.000]}   # box
  - {name: box2, shape: {box: [0.250, 0.250, 0.200]}, start: [0.168, 0.000]}   # box
  - {name: box3, shape: {box: [0.250, 0.250, 0.200]}, start: [0.531, 0.000]}   # box
