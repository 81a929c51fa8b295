# corridor_test_016: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000016: agent_radius=0.230 boxes=6 corridor=0.653x4.720
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_016
bounds: [-4.477, -3.266, 4.477, 3.266]
robot: robots/disc_agent_r230.urdf
agent_start: [3.844, -0.910]
object: {name: target, shape: {box: [0.329, 0.329, 0.200]}, start: [3.941, 2.521]}
goal: {center: [-3.704, 1.193], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.720, 2.939, 0.4]}, pose: [-0.396, 1.796]}
  - {shape: {box: [4.720, 2.938, 0.4]}, pose: [-0.396, -1.796]}
movables:
  - {name: box1, shape: {box: [0.593, 0.593, 0.200]}, start: [1.388, -0.001]}   # box
  - {name: box2, shape: {box: [0.593, 0.593, 0.200]}, start: [0.667, -0.001]}   # box
  - {name: box3, shape: {box: [0.593, 0.593, 0.200]}, start: [0.003, -0.001]}   # box
  - {name: box4, shape: {box: [0.593, 0.593, 0.200]}, start: [-0.660, -0.001]}   # box
  - {name: box5, shape: {box: [0.593, 0.593, 0.200]}, start: [-1.503, -0.001]}   # box
  - {name: box6, shape: {box: [0.593, 0.593, 0.200]}, start: [-2.224, -0.001]}   # box
