# corridor_test_004: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000004: agent_radius=0.100 boxes=5 corridor=0.260x1.954
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_004
bounds: [-2.477, -1.630, 2.477, 1.630]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.813, -0.427]
object: {name: target, shape: {cylinder: [0.067, 0.200]}, start: [-2.026, 0.583]}
goal: {center: [1.833, -0.077], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.954, 1.500, 0.4]}, pose: [0.100, -0.880]}
  - {shape: {box: [1.954, 1.500, 0.4]}, pose: [0.100, 0.880]}
movables:
  - {name: box1, shape: {box: [0.200, 0.200, 0.200]}, start: [-0.565, 0.000]}   # box
  - {name: box2, shape: {box: [0.200, 0.200, 0.200]}, start: [-0.300, 0.000]}   # box
  - {name: box3, shape: {box: [0.200, 0.200, 0.200]}, start: [0.013, 0.000]}   # box
  - {name: box4, shape: {box: [0.200, 0.200, 0.200]}, start: [0.351, 0.000]}   # box
  - {name: box5, shape: {box: [0.200, 0.200, 0.200]}, start: [0.750, 0.000]}   # box
