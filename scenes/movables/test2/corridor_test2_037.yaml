# corridor_test2_037: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000037: agent_radius=0.120 boxes=2 corridor=0.310x0.954
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_037
bounds: [-2.042, -1.145, 2.042, 1.145]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.425, 0.798]
object: {name: target, shape: {box: [0.148, 0.148, 0.200]}, start: [-1.800, 0.581]}
goal: {center: [1.571, 0.007], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.954, 0.990, 0.4]}, pose: [0.165, 0.650]}
  - {shape: {box: [0.954, 0.990, 0.4]}, pose: [0.165, -0.650]}
movables:
  - {name: box1, shape: {box: [0.250, 0.250, 0.200]}, start: [-0.036, 0.000]}   # box
  - {name: box2, shape: {box: [0.250, 0.250, 0.200]}, start: [0.349, 0.000]}   # box
