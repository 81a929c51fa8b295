# corridor_test_029: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000029: agent_radius=0.150 boxes=5 corridor=0.403x2.842
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_029
bounds: [-3.093, -2.231, 3.093, 2.231]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.750, -1.467]
object: {name: target, shape: {box: [0.252, 0.252, 0.200]}, start: [-2.718, 1.898]}
goal: {center: [2.185, -0.071], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.842, 2.029, 0.4]}, pose: [0.272, 1.216]}
  - {shape: {box: [2.842, 2.029, 0.4]}, pose: [0.272, -1.216]}
movables:
  - {name: box1, shape: {box: [0.343, 0.343, 0.200]}, start: [-0.854, -0.000]}   # box
  - {name: box2, shape: {box: [0.343, 0.343, 0.200]}, start: [-0.366, -0.000]}   # box
  - {name: box3, shape: {box: [0.343, 0.343, 0.200]}, start: [0.127, -0.000]}   # box
  - {name: box4, shape: {box: [0.343, 0.343, 0.200]}, start: [0.672, -0.000]}   # box
  - {name: box5, shape: {box: [0.343, 0.343, 0.200]}, start: [1.229, -0.000]}   # box
