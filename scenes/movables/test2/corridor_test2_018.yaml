# corridor_test2_018: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000018: agent_radius=0.160 boxes=2 corridor=0.430x1.418
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_018
bounds: [-2.434, -1.405, 2.434, 1.405]
robot: robots/disc_agent_r160.urdf
agent_start: [1.941, 0.074]
object: {name: target, shape: {cylinder: [0.105, 0.200]}, start: [2.018, -0.913]}
goal: {center: [-1.622, -0.349], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.418, 1.190, 0.4]}, pose: [-0.285, -0.810]}
  - {shape: {box: [1.418, 1.190, 0.4]}, pose: [-0.285, 0.810]}
movables:
  - {name: box1, shape: {box: [0.370, 0.370, 0.200]}, start: [-0.038, 0.000]}   # box
  - {name: box2, shape: {box: [0.370, 0.370, 0.200]}, start: [-0.654, 0.000]}   # box
