# corridor_test_013: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000013: agent_radius=0.230 boxes=5 corridor=0.611x3.895
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_013
bounds: [-4.043, -3.119, 4.043, 3.119]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.362, 0.179]
object: {name: target, shape: {cylinder: [0.210, 0.200]}, start: [-3.286, 2.622]}
goal: {center: [3.498, -0.673], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.895, 2.814, 0.4]}, pose: [0.375, 1.712]}
  - {shape: {box: [3.895, 2.812, 0.4]}, pose: [0.375, -1.712]}
movables:
  - {name: box1, shape: {box: [0.551, 0.551, 0.200]}, start: [-1.092, -0.001]}   # box
  - {name: box2, shape: {box: [0.551, 0.551, 0.200]}, start: [-0.461, -0.001]}   # box
  - {name: box3, shape: {box: [0.551, 0.551, 0.200]}, start: [0.329, -0.001]}   # box
  - {name: box4, shape: {box: [0.551, 0.551, 0.200]}, start: [1.032, -0.001]}   # box
  - {name: box5, shape: {box: [0.551, 0.551, 0.200]}, start: [1.709, -0.001]}   # box
