# corridor_test_034: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000034: agent_radius=0.220 boxes=5 corridor=0.604x3.910
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_034
bounds: [-4.007, -3.074, 4.007, 3.074]
robot: robots/disc_agent_r220.urdf
agent_start: [-3.427, 1.633]
object: {name: target, shape: {box: [0.411, 0.411, 0.200]}, start: [-3.491, -1.209]}
goal: {center: [2.940, -0.924], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.910, 2.772, 0.4]}, pose: [0.372, 1.688]}
  - {shape: {box: [3.910, 2.772, 0.4]}, pose: [0.372, -1.688]}
movables:
  - {name: box1, shape: {box: [0.544, 0.544, 0.200]}, start: [-1.105, 0.000]}   # box
  - {name: box2, shape: {box: [0.544, 0.544, 0.200]}, start: [-0.360, 0.000]}   # box
  - {name: box3, shape: {box: [0.544, 0.544, 0.200]}, start: [0.300, 0.000]}   # box
  - {name: box4, shape: {box: [0.544, 0.544, 0.200]}, start: [1.040, 0.000]}   # box
  - {name: box5, shape: {box: [0.544, 0.544, 0.200]}, start: [1.775, 0.000]}   # box
