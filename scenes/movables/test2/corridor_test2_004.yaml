# corridor_test2_004: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000004: agent_radius=0.100 boxes=6 corridor=0.275x2.326
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_004
bounds: [-2.671, -1.683, 2.671, 1.683]
robot: robots/disc_agent_r100.urdf
agent_start: [2.063, -0.536]
object: {name: target, shape: {cylinder: [0.082, 0.200]}, start: [2.349, 0.197]}
goal: {center: [-1.831, -0.378], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.326, 1.546, 0.4]}, pose: [-0.107, 0.910]}
  - {shape: {box: [2.326, 1.545, 0.4]}, pose: [-0.107, -0.910]}
movables:
  - {name: box1, shape: {box: [0.215, 0.215, 0.200]}, start: [0.787, -0.000]}   # box
  - {name: box2, shape: {box: [0.215, 0.215, 0.200]}, start: [0.478, -0.000]}   # box
  - {name: box3, shape: {box: [0.215, 0.215, 0.200]}, start: [0.014, -0.000]}   # box
  - {name: box4, shape: {box: [0.215, 0.215, 0.200]}, start: [-0.317, -0.000]}   # box
  - {name: box5, shape: {box: [0.215, 0.215, 0.200]}, start: [-0.675, -0.000]}   # box
  - {name: box6, shape: {box: [0.215, 0.215, 0.200]}, start: [-0.970, -0.000]}   # box
