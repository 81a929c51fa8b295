# corridor_test_036: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000036: agent_radius=0.170 boxes=4 corridor=0.484x2.299
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_036
bounds: [-2.942, -2.030, 2.942, 2.030]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.439, 0.665]
object: {name: target, shape: {cylinder: [0.151, 0.200]}, start: [-2.284, -0.377]}
goal: {center: [2.023, 1.399], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.299, 1.788, 0.4]}, pose: [0.312, -1.136]}
  - {shape: {box: [2.299, 1.788, 0.4]}, pose: [0.312, 1.136]}
movables:
  - {name: box1, shape: {box: [0.424, 0.424, 0.200]}, start: [-0.473, 0.000]}   # box
  - {name: box2, shape: {box: [0.424, 0.424, 0.200]}, start: [0.059, 0.000]}   # box
  - {name: box3, shape: {box: [0.424, 0.424, 0.200]}, start: [0.537, 0.000]}   # box
  - {name: box4, shape: {box: [0.424, 0.424, 0.200]}, start: [1.086, 0.000]}   # box
