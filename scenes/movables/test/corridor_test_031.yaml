# corridor_test_031: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000031: agent_radius=0.210 boxes=2 corridor=0.529x1.680
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_031
bounds: [-2.815, -1.654, 2.815, 1.654]
robot: robots/disc_agent_r210.urdf
agent_start: [-2.234, 1.221]
object: {name: target, shape: {cylinder: [0.142, 0.200]}, start: [-2.137, 0.171]}
goal: {center: [1.862, 0.689], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.680, 1.389, 0.4]}, pose: [0.335, -0.959]}
  - {shape: {box: [1.680, 1.389, 0.4]}, pose: [0.335, 0.959]}
movables:
  - {name: box1, shape: {box: [0.469, 0.469, 0.200]}, start: [-0.014, 0.000]}   # box
  - {name: box2, shape: {box: [0.469, 0.469, 0.200]}, start: [0.621, 0.000]}   # box
