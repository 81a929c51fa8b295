# corridor_test_037: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000037: agent_radius=0.160 boxes=5 corridor=0.469x2.833
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_037
bounds: [-3.161, -2.482, 3.161, 2.482]
robot: robots/disc_agent_r160.urdf
agent_start: [-2.568, 0.754]
object: {name: target, shape: {cylinder: [0.123, 0.200]}, start: [-2.545, -0.236]}
goal: {center: [2.680, -1.463], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.833, 2.248, 0.4]}, pose: [0.304, 1.358]}
  - {shape: {box: [2.833, 2.246, 0.4]}, pose: [0.304, -1.358]}
movables:
  - {name: box1, shape: {box: [0.409, 0.409, 0.200]}, start: [-0.791, -0.001]}   # box
  - {name: box2, shape: {box: [0.409, 0.409, 0.200]}, start: [-0.179, -0.001]}   # box
  - {name: box3, shape: {box: [0.409, 0.409, 0.200]}, start: [0.293, -0.001]}   # box
  - {name: box4, shape: {box: [0.409, 0.409, 0.200]}, start: [0.794, -0.001]}   # box
  - {name: box5, shape: {box: [0.409, 0.409, 0.200]}, start: [1.300, -0.001]}   # box
