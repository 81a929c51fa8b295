# corridor_test2_034: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000034: agent_radius=0.140 boxes=5 corridor=0.354x2.595
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_034
bounds: [-2.925, -2.039, 2.925, 2.039]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.588, -0.246]
object: {name: target, shape: {box: [0.165, 0.165, 0.200]}, start: [-2.540, -1.150]}
goal: {center: [2.364, -0.372], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.595, 1.862, 0.4]}, pose: [0.227, -1.108]}
  - {shape: {box: [2.595, 1.862, 0.4]}, pose: [0.227, 1.108]}
movables:
  - {name: box1, shape: {box: [0.294, 0.294, 0.200]}, start: [-0.698, 0.000]}   # box
  - {name: box2, shape: {box: [0.294, 0.294, 0.200]}, start: [-0.216, 0.000]}   # box
  - {name: box3, shape: {box: [0.294, 0.294, 0.200]}, start: [0.244, 0.000]}   # box
  - {name: box4, shape: {box: [0.294, 0.294, 0.200]}, start: [0.736, 0.000]}   # box
  - {name: box5, shape: {box: [0.294, 0.294, 0.200]}, start: [1.202, 0.000]}   # box
