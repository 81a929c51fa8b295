# corridor_test2_002: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000002: agent_radius=0.210 boxes=1 corridor=0.571x0.913
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_002
bounds: [-2.452, -1.717, 2.452, 1.717]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.802, -0.822]
object: {name: target, shape: {cylinder: [0.143, 0.200]}, start: [-1.815, 0.965]}
goal: {center: [1.902, 0.648], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.913, 1.432, 0.4]}, pose: [0.356, -1.001]}
  - {shape: {box: [0.913, 1.430, 0.4]}, pose: [0.356, 1.001]}
movables:
  - {name: box1, shape: {box: [0.511, 0.511, 0.200]}, start: [0.334, 0.001]}   # box
