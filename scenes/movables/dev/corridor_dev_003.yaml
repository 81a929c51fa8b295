# corridor_dev_003: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 3: agent_radius=0.110 boxes=4 corridor=0.312x1.729
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_003
bounds: [-2.411, -1.480, 2.411, 1.480]
robot: robots/disc_agent_r110.urdf
agent_start: [1.879, -0.445]
object: {name: target, shape: {box: [0.136, 0.136, 0.200]}, start: [1.875, -0.010]}
goal: {center: [-1.758, 0.399], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.729, 1.324, 0.4]}, pose: [-0.146, -0.818]}
  - {shape: {box: [1.729, 1.324, 0.4]}, pose: [-0.146, 0.818]}
movables:
  - {name: box1, shape: {box: [0.252, 0.252, 0.200]}, start: [0.474, 0.000]}   # box
  - {name: box2, shape: {box: [0.252, 0.252, 0.200]}, start: [0.067, 0.000]}   # box
  - {name: box3, shape: {box: [0.252, 0.252, 0.200]}, start: [-0.319, 0.000]}   # box
  - {name: box4, shape: {box: [0.252, 0.252, 0.200]}, start: [-0.685, 0.000]}   # box
