# corridor_test_017: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000017: agent_radius=0.110 boxes=4 corridor=0.280x1.790
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_017
bounds: [-2.425, -1.400, 2.425, 1.400]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.969, 1.093]
object: {name: target, shape: {cylinder: [0.068, 0.200]}, start: [-1.947, 0.400]}
goal: {center: [1.697, -0.538], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.790, 1.260, 0.4]}, pose: [0.130, -0.770]}
  - {shape: {box: [1.790, 1.260, 0.4]}, pose: [0.130, 0.770]}
movables:
  - {name: box1, shape: {box: [0.220, 0.220, 0.200]}, start: [-0.462, 0.000]}   # box
  - {name: box2, shape: {box: [0.220, 0.220, 0.200]}, start: [0.007, 0.000]}   # box
  - {name: box3, shape: {box: [0.220, 0.220, 0.200]}, start: [0.319, 0.000]}   # box
  - {name: box4, shape: {box: [0.220, 0.220, 0.200]}, start: [0.707, 0.000]}   # box
