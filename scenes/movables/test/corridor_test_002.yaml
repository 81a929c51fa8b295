# corridor_test_002: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000002: agent_radius=0.220 boxes=2 corridor=0.631x1.734
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_002
bounds: [-2.933, -1.827, 2.933, 1.827]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.458, -0.804]
object: {name: target, shape: {cylinder: [0.197, 0.200]}, start: [-2.405, 0.972]}
goal: {center: [2.000, -0.557], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.734, 1.511, 0.4]}, pose: [0.385, 1.071]}
  - {shape: {box: [1.734, 1.510, 0.4]}, pose: [0.385, -1.071]}
movables:
  - {name: box1, shape: {box: [0.571, 0.571, 0.200]}, start: [-0.002, -0.000]}   # box
  - {name: box2, shape: {box: [0.571, 0.571, 0.200]}, start: [0.656, -0.000]}   # box
