# corridor_test_021: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000021: agent_radius=0.220 boxes=3 corridor=0.654x2.469
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_021
bounds: [-3.312, -2.555, 3.312, 2.555]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.743, -0.501]
object: {name: target, shape: {cylinder: [0.200, 0.200]}, start: [-2.669, -2.038]}
goal: {center: [2.112, -0.256], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.469, 2.228, 0.4]}, pose: [0.397, 1.441]}
  - {shape: {box: [2.469, 2.228, 0.4]}, pose: [0.397, -1.441]}
movables:
  - {name: box1, shape: {box: [0.594, 0.594, 0.200]}, start: [-0.400, 0.000]}   # box
  - {name: box2, shape: {box: [0.594, 0.594, 0.200]}, start: [0.369, 0.000]}   # box
  - {name: box3, shape: {box: [0.594, 0.594, 0.200]}, start: [1.152, 0.000]}   # box
