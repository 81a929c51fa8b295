# corridor_test_019: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000019: agent_radius=0.140 boxes=6 corridor=0.419x3.134
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_019
bounds: [-3.227, -2.267, 3.227, 2.267]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.900, 0.853]
object: {name: target, shape: {cylinder: [0.130, 0.200]}, start: [-2.656, -1.509]}
goal: {center: [2.436, -0.974], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.134, 2.058, 0.4]}, pose: [0.259, 1.238]}
  - {shape: {box: [3.134, 2.057, 0.4]}, pose: [0.259, -1.238]}
movables:
  - {name: box1, shape: {box: [0.359, 0.359, 0.200]}, start: [-0.891, -0.000]}   # box
  - {name: box2, shape: {box: [0.359, 0.359, 0.200]}, start: [-0.296, -0.000]}   # box
  - {name: box3, shape: {box: [0.359, 0.359, 0.200]}, start: [0.131, -0.000]}   # box
  - {name: box4, shape: {box: [0.359, 0.359, 0.200]}, start: [0.608, -0.000]}   # box
  - {name: box5, shape: {box: [0.359, 0.359, 0.200]}, start: [1.075, -0.000]}   # box
  - {name: box6, shape: {box: [0.359, 0.359, 0.200]}, start: [1.485, -0.000]}   # box
