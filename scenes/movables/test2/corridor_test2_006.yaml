# corridor_test2_006: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000006: agent_radius=0.130 boxes=2 corridor=0.361x1.138
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_006
bounds: [-2.180, -1.242, 2.180, 1.242]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.498, 0.434]
object: {name: target, shape: {box: [0.206, 0.206, 0.200]}, start: [-1.842, -0.257]}
goal: {center: [1.358, -0.602], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.138, 1.062, 0.4]}, pose: [0.211, -0.711]}
  - {shape: {box: [1.138, 1.061, 0.4]}, pose: [0.211, 0.711]}
movables:
  - {name: box1, shape: {box: [0.301, 0.301, 0.200]}, start: [-0.059, 0.000]}   # box
  - {name: box2, shape: {box: [0.301, 0.301, 0.200]}, start: [0.389, 0.000]}   # box
