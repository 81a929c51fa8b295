# corridor_test_022: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000022: agent_radius=0.150 boxes=4 corridor=0.400x2.201
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_022
bounds: [-2.771, -1.780, 2.771, 1.780]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.362, 0.986]
object: {name: target, shape: {box: [0.267, 0.267, 0.200]}, start: [-2.167, -1.375]}
goal: {center: [2.010, 0.182], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.201, 1.580, 0.4]}, pose: [0.270, -0.990]}
  - {shape: {box: [2.201, 1.580, 0.4]}, pose: [0.270, 0.990]}
movables:
  - {name: box1, shape: {box: [0.340, 0.340, 0.200]}, start: [-0.543, 0.000]}   # box
  - {name: box2, shape: {box: [0.340, 0.340, 0.200]}, start: [-0.095, 0.000]}   # box
  - {name: box3, shape: {box: [0.340, 0.340, 0.200]}, start: [0.329, 0.000]}   # box
  - {name: box4, shape: {box: [0.340, 0.340, 0.200]}, start: [0.892, 0.000]}   # box
