# corridor_test2_015: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000015: agent_radius=0.220 boxes=6 corridor=0.579x4.414
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_015
bounds: [-4.247, -2.987, 4.247, 2.987]
robot: robots/disc_agent_r220.urdf
agent_start: [3.519, 0.617]
object: {name: target, shape: {cylinder: [0.184, 0.200]}, start: [3.644, -2.015]}
goal: {center: [-3.310, 2.136], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.414, 2.698, 0.4]}, pose: [-0.359, 1.638]}
  - {shape: {box: [4.414, 2.696, 0.4]}, pose: [-0.359, -1.638]}
movables:
  - {name: box1, shape: {box: [0.519, 0.519, 0.200]}, start: [1.372, -0.001]}   # box
  - {name: box2, shape: {box: [0.519, 0.519, 0.200]}, start: [0.712, -0.001]}   # box
  - {name: box3, shape: {box: [0.519, 0.519, 0.200]}, start: [-0.034, -0.001]}   # box
  - {name: box4, shape: {box: [0.519, 0.519, 0.200]}, start: [-0.726, -0.001]}   # box
  - {name: box5, shape: {box: [0.519, 0.519, 0.200]}, start: [-1.402, -0.001]}   # box
  - {name: box6, shape: {box: [0.519, 0.519, 0.200]}, start: [-2.138, -0.001]}   # box
