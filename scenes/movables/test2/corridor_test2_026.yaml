# corridor_test2_026: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000026: agent_radius=0.150 boxes=1 corridor=0.381x0.874
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_026
bounds: [-2.098, -1.312, 2.098, 1.312]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.386, -0.361]
object: {name: target, shape: {cylinder: [0.123, 0.200]}, start: [-1.811, 0.080]}
goal: {center: [1.370, -0.374], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.874, 1.122, 0.4]}, pose: [0.260, 0.751]}
  - {shape: {box: [0.874, 1.121, 0.4]}, pose: [0.260, -0.751]}
movables:
  - {name: box1, shape: {box: [0.321, 0.321, 0.200]}, start: [0.240, -0.000]}   # box
