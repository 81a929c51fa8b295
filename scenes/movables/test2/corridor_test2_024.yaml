# corridor_test2_024: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000024: agent_radius=0.110 boxes=3 corridor=0.326x1.578
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_024
bounds: [-2.342, -1.515, 2.342, 1.515]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.995, 1.264]
object: {name: target, shape: {cylinder: [0.097, 0.200]}, start: [-1.950, 0.843]}
goal: {center: [1.691, -0.936], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.578, 1.352, 0.4]}, pose: [0.153, -0.839]}
  - {shape: {box: [1.578, 1.352, 0.4]}, pose: [0.153, 0.839]}
movables:
  - {name: box1, shape: {box: [0.266, 0.266, 0.200]}, start: [-0.347, 0.000]}   # box
  - {name: box2, shape: {box: [0.266, 0.266, 0.200]}, start: [0.108, 0.000]}   # box
  - {name: box3, shape: {box: [0.266, 0.266, 0.200]}, start: [0.619, 0.000]}   # box
