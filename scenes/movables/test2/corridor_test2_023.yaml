# corridor_test2_023: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000023: agent_radius=0.110 boxes=6 corridor=0.309x2.727
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_023
bounds: [-2.908, -1.822, 2.908, 1.822]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.449, 0.291]
object: {name: target, shape: {cylinder: [0.074, 0.200]}, start: [-2.329, 1.523]}
goal: {center: [1.994, 1.217], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.727, 1.667, 0.4]}, pose: [0.145, 0.988]}
  - {shape: {box: [2.727, 1.666, 0.4]}, pose: [0.145, -0.988]}
movables:
  - {name: box1, shape: {box: [0.249, 0.249, 0.200]}, start: [-0.889, -0.001]}   # box
  - {name: box2, shape: {box: [0.249, 0.249, 0.200]}, start: [-0.392, -0.001]}   # box
  - {name: box3, shape: {box: [0.249, 0.249, 0.200]}, start: [0.006, -0.001]}   # box
  - {name: box4, shape: {box: [0.249, 0.249, 0.200]}, start: [0.370, -0.001]}   # box
  - {name: box5, shape: {box: [0.249, 0.249, 0.200]}, start: [0.794, -0.001]}   # box
  - {name: box6, shape: {box: [0.249, 0.249, 0.200]}, start: [1.169, -0.001]}   # box
