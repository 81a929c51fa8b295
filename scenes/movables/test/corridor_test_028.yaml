# corridor_test_028: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000028: agent_radius=0.220 boxes=1 corridor=0.588x1.031
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_028
bounds: [-2.560, -1.762, 2.560, 1.762]
robot: robots/disc_agent_r220.urdf
agent_start: [1.801, -1.247]
object: {name: target, shape: {cylinder: [0.134, 0.200]}, start: [2.023, 0.852]}
goal: {center: [-1.886, 0.713], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.031, 1.468, 0.4]}, pose: [-0.364, -1.028]}
  - {shape: {box: [1.031, 1.468, 0.4]}, pose: [-0.364, 1.028]}
movables:
  - {name: box1, shape: {box: [0.528, 0.528, 0.200]}, start: [-0.309, 0.000]}   # box
