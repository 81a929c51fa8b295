# corridor_test_007: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000007: agent_radius=0.120 boxes=5 corridor=0.311x2.330
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_007
bounds: [-2.731, -1.849, 2.731, 1.849]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.269, -0.933]
object: {name: target, shape: {box: [0.130, 0.130, 0.200]}, start: [-2.369, -1.389]}
goal: {center: [1.801, 0.294], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.330, 1.694, 0.4]}, pose: [0.165, 1.002]}
  - {shape: {box: [2.330, 1.692, 0.4]}, pose: [0.165, -1.002]}
movables:
  - {name: box1, shape: {box: [0.251, 0.251, 0.200]}, start: [-0.666, -0.000]}   # box
  - {name: box2, shape: {box: [0.251, 0.251, 0.200]}, start: [-0.244, -0.000]}   # box
  - {name: box3, shape: {box: [0.251, 0.251, 0.200]}, start: [0.228, -0.000]}   # box
  - {name: box4, shape: {box: [0.251, 0.251, 0.200]}, start: [0.635, -0.000]}   # box
  - {name: box5, shape: {box: [0.251, 0.251, 0.200]}, start: [0.975, -0.000]}   # box
