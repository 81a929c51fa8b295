# corridor_test2_031: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000031: agent_radius=0.150 boxes=3 corridor=0.392x1.691
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_031
bounds: [-2.512, -1.760, 2.512, 1.760]
robot: robots/disc_agent_r150.urdf
agent_start: [1.866, 1.161]
object: {name: target, shape: {cylinder: [0.091, 0.200]}, start: [1.870, -0.518]}
goal: {center: [-2.006, 0.245], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.691, 1.564, 0.4]}, pose: [-0.266, 0.978]}
  - {shape: {box: [1.691, 1.564, 0.4]}, pose: [-0.266, -0.978]}
movables:
  - {name: box1, shape: {box: [0.332, 0.332, 0.200]}, start: [0.226, 0.000]}   # box
  - {name: box2, shape: {box: [0.332, 0.332, 0.200]}, start: [-0.205, 0.000]}   # box
  - {name: box3, shape: {box: [0.332, 0.332, 0.200]}, start: [-0.727, 0.000]}   # box
