# corridor_test_027: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000027: agent_radius=0.120 boxes=6 corridor=0.314x2.787
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_027
bounds: [-2.961, -1.859, 2.961, 1.859]
robot: robots/disc_agent_r120.urdf
agent_start: [2.591, 0.805]
object: {name: target, shape: {cylinder: [0.092, 0.200]}, start: [2.618, -0.194]}
goal: {center: [-2.030, -1.149], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.787, 1.702, 0.4]}, pose: [-0.167, 1.008]}
  - {shape: {box: [2.787, 1.702, 0.4]}, pose: [-0.167, -1.008]}
movables:
  - {name: box1, shape: {box: [0.254, 0.254, 0.200]}, start: [0.839, 0.000]}   # box
  - {name: box2, shape: {box: [0.254, 0.254, 0.200]}, start: [0.454, 0.000]}   # box
  - {name: box3, shape: {box: [0.254, 0.254, 0.200]}, start: [0.018, 0.000]}   # box
  - {name: box4, shape: {box: [0.254, 0.254, 0.200]}, start: [-0.345, 0.000]}   # box
  - {name: box5, shape: {box: [0.254, 0.254, 0.200]}, start: [-0.761, 0.000]}   # box
  - {name: box6, shape: {box: [0.254, 0.254, 0.200]}, start: [-1.235, 0.000]}   # box
