# corridor_test_020: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000020: agent_radius=0.240 boxes=4 corridor=0.614x3.101
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_020
bounds: [-3.688, -2.495, 3.688, 2.495]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.974, -0.220]
object: {name: target, shape: {cylinder: [0.174, 0.200]}, start: [-3.303, -2.121]}
goal: {center: [3.065, -1.195], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.101, 2.188, 0.4]}, pose: [0.377, 1.401]}
  - {shape: {box: [3.101, 2.188, 0.4]}, pose: [0.377, -1.401]}
movables:
  - {name: box1, shape: {box: [0.554, 0.554, 0.200]}, start: [-0.764, 0.000]}   # box
  - {name: box2, shape: {box: [0.554, 0.554, 0.200]}, start: [0.030, 0.000]}   # box
  - {name: box3, shape: {box: [0.554, 0.554, 0.200]}, start: [0.768, 0.000]}   # box
  - {name: box4, shape: {box: [0.554, 0.554, 0.200]}, start: [1.412, 0.000]}   # box
