# corridor_test2_036: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000036: agent_radius=0.140 boxes=2 corridor=0.405x1.158
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_036
bounds: [-2.232, -1.328, 2.232, 1.328]
robot: robots/disc_agent_r140.urdf
agent_start: [1.935, 0.383]
object: {name: target, shape: {box: [0.200, 0.200, 0.200]}, start: [1.754, -0.270]}
goal: {center: [-1.402, -0.557], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.158, 1.126, 0.4]}, pose: [-0.252, 0.765]}
  - {shape: {box: [1.158, 1.124, 0.4]}, pose: [-0.252, -0.765]}
movables:
  - {name: box1, shape: {box: [0.345, 0.345, 0.200]}, start: [0.014, -0.001]}   # box
  - {name: box2, shape: {box: [0.345, 0.345, 0.200]}, start: [-0.501, -0.001]}   # box
