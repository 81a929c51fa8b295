# corridor_test_010: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000010: agent_radius=0.100 boxes=1 corridor=0.282x0.779
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_010
bounds: [-1.901, -1.063, 1.901, 1.063]
robot: robots/disc_agent_r100.urdf
agent_start: [1.463, -0.292]
object: {name: target, shape: {box: [0.137, 0.137, 0.200]}, start: [1.567, 0.646]}
goal: {center: [-1.266, 0.603], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.779, 0.922, 0.4]}, pose: [-0.111, 0.602]}
  - {shape: {box: [0.779, 0.922, 0.4]}, pose: [-0.111, -0.602]}
movables:
  - {name: box1, shape: {box: [0.222, 0.222, 0.200]}, start: [-0.091, 0.000]}   # box
