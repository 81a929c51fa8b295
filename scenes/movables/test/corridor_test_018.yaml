# corridor_test_018: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000018: agent_radius=0.130 boxes=3 corridor=0.336x1.691
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_018
bounds: [-2.444, -1.580, 2.444, 1.580]
robot: robots/disc_agent_r130.urdf
agent_start: [1.772, 0.318]
object: {name: target, shape: {box: [0.167, 0.167, 0.200]}, start: [1.746, -0.807]}
goal: {center: [-1.963, 0.820], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.691, 1.412, 0.4]}, pose: [-0.198, -0.874]}
  - {shape: {box: [1.691, 1.412, 0.4]}, pose: [-0.198, 0.874]}
movables:
  - {name: box1, shape: {box: [0.276, 0.276, 0.200]}, start: [0.214, 0.000]}   # box
  - {name: box2, shape: {box: [0.276, 0.276, 0.200]}, start: [-0.222, 0.000]}   # box
  - {name: box3, shape: {box: [0.276, 0.276, 0.200]}, start: [-0.695, 0.000]}   # box
