# corridor_test_003: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000003: agent_radius=0.250 boxes=1 corridor=0.664x1.095
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_003
bounds: [-2.750, -1.936, 2.750, 1.936]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.190, 0.092]
object: {name: target, shape: {box: [0.464, 0.464, 0.200]}, start: [-2.364, 1.334]}
goal: {center: [1.525, -0.705], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.095, 1.604, 0.4]}, pose: [0.402, 1.134]}
  - {shape: {box: [1.095, 1.604, 0.4]}, pose: [0.402, -1.134]}
movables:
  - {name: box1, shape: {box: [0.604, 0.604, 0.200]}, start: [0.389, 0.000]}   # box
