# corridor_test2_038: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000038: agent_radius=0.110 boxes=1 corridor=0.311x0.830
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_038
bounds: [-1.961, -1.127, 1.961, 1.127]
robot: robots/disc_agent_r110.urdf
agent_start: [1.509, 0.777]
object: {name: target, shape: {box: [0.157, 0.157, 0.200]}, start: [1.567, -0.872]}
goal: {center: [-1.075, 0.345], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.830, 0.972, 0.4]}, pose: [-0.145, -0.641]}
  - {shape: {box: [0.830, 0.971, 0.4]}, pose: [-0.145, 0.641]}
movables:
  - {name: box1, shape: {box: [0.251, 0.251, 0.200]}, start: [-0.116, 0.000]}   # box
