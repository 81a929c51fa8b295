# corridor_test2_007: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000007: agent_radius=0.190 boxes=6 corridor=0.523x4.151
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_007
bounds: [-3.967, -2.731, 3.967, 2.731]
robot: robots/disc_agent_r190.urdf
agent_start: [3.439, -1.422]
object: {name: target, shape: {box: [0.357, 0.357, 0.200]}, start: [3.633, 1.538]}
goal: {center: [-3.018, -0.669], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.151, 2.470, 0.4]}, pose: [-0.331, 1.496]}
  - {shape: {box: [4.151, 2.469, 0.4]}, pose: [-0.331, -1.496]}
movables:
  - {name: box1, shape: {box: [0.463, 0.463, 0.200]}, start: [1.258, -0.000]}   # box
  - {name: box2, shape: {box: [0.463, 0.463, 0.200]}, start: [0.580, -0.000]}   # box
  - {name: box3, shape: {box: [0.463, 0.463, 0.200]}, start: [-0.004, -0.000]}   # box
  - {name: box4, shape: {box: [0.463, 0.463, 0.200]}, start: [-0.604, -0.000]}   # box
  - {name: box5, shape: {box: [0.463, 0.463, 0.200]}, start: [-1.221, -0.000]}   # box
  - {name: box6, shape: {box: [0.463, 0.463, 0.200]}, start: [-1.934, -0.000]}   # box
