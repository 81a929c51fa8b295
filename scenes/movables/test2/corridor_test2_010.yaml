# corridor_test2_010: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000010: agent_radius=0.100 boxes=4 corridor=0.276x1.930
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_010
bounds: [-2.473, -1.370, 2.473, 1.370]
robot: robots/disc_agent_r100.urdf
agent_start: [2.115, 0.456]
object: {name: target, shape: {cylinder: [0.064, 0.200]}, start: [2.210, -0.540]}
goal: {center: [-1.678, -0.259], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.930, 1.232, 0.4]}, pose: [-0.108, -0.754]}
  - {shape: {box: [1.930, 1.232, 0.4]}, pose: [-0.108, 0.754]}
movables:
  - {name: box1, shape: {box: [0.216, 0.216, 0.200]}, start: [0.517, 0.000]}   # box
  - {name: box2, shape: {box: [0.216, 0.216, 0.200]}, start: [0.056, 0.000]}   # box
  - {name: box3, shape: {box: [0.216, 0.216, 0.200]}, start: [-0.293, 0.000]}   # box
  - {name: box4, shape: {box: [0.216, 0.216, 0.200]}, start: [-0.630, 0.000]}   # box
