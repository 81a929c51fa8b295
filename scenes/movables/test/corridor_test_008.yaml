# corridor_test_008: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000008: agent_radius=0.180 boxes=3 corridor=0.524x2.092
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_008
bounds: [-2.898, -2.150, 2.898, 2.150]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.401, -0.995]
object: {name: target, shape: {cylinder: [0.186, 0.200]}, start: [-2.252, 0.138]}
goal: {center: [2.213, -0.751], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.092, 1.888, 0.4]}, pose: [0.332, 1.206]}
  - {shape: {box: [2.092, 1.888, 0.4]}, pose: [0.332, -1.206]}
movables:
  - {name: box1, shape: {box: [0.464, 0.464, 0.200]}, start: [-0.252, 0.000]}   # box
  - {name: box2, shape: {box: [0.464, 0.464, 0.200]}, start: [0.400, 0.000]}   # box
  - {name: box3, shape: {box: [0.464, 0.464, 0.200]}, start: [0.951, 0.000]}   # box
