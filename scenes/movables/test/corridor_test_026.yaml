# corridor_test_026: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000026: agent_radius=0.200 boxes=1 corridor=0.501x0.976
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_026
bounds: [-2.409, -1.592, 2.409, 1.592]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.808, -0.557]
object: {name: target, shape: {cylinder: [0.165, 0.200]}, start: [-1.645, 0.175]}
goal: {center: [1.324, 1.101], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.976, 1.342, 0.4]}, pose: [0.321, -0.921]}
  - {shape: {box: [0.976, 1.340, 0.4]}, pose: [0.321, 0.921]}
movables:
  - {name: box1, shape: {box: [0.441, 0.441, 0.200]}, start: [0.325, 0.001]}   # box
