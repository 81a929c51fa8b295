# corridor_test2_017: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000017: agent_radius=0.140 boxes=3 corridor=0.399x1.746
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_017
bounds: [-2.523, -1.758, 2.523, 1.758]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.109, -1.143]
object: {name: target, shape: {box: [0.190, 0.190, 0.200]}, start: [-2.121, -0.276]}
goal: {center: [1.734, 0.723], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.746, 1.558, 0.4]}, pose: [0.250, 0.978]}
  - {shape: {box: [1.746, 1.558, 0.4]}, pose: [0.250, -0.979]}
movables:
  - {name: box1, shape: {box: [0.339, 0.339, 0.200]}, start: [-0.207, -0.000]}   # box
  - {name: box2, shape: {box: [0.339, 0.339, 0.200]}, start: [0.214, -0.000]}   # box
  - {name: box3, shape: {box: [0.339, 0.339, 0.200]}, start: [0.752, -0.000]}   # box
