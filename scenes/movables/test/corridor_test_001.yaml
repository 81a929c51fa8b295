# corridor_test_001: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000001: agent_radius=0.160 boxes=6 corridor=0.402x3.255
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_001
bounds: [-3.339, -2.247, 3.339, 2.247]
robot: robots/disc_agent_r160.urdf
agent_start: [3.018, 1.355]
object: {name: target, shape: {box: [0.190, 0.190, 0.200]}, start: [2.672, 1.709]}
goal: {center: [-2.873, -1.097], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.255, 2.046, 0.4]}, pose: [-0.271, -1.224]}
  - {shape: {box: [3.255, 2.046, 0.4]}, pose: [-0.271, 1.224]}
movables:
  - {name: box1, shape: {box: [0.342, 0.342, 0.200]}, start: [1.063, 0.000]}   # box
  - {name: box2, shape: {box: [0.342, 0.342, 0.200]}, start: [0.540, 0.000]}   # box
  - {name: box3, shape: {box: [0.342, 0.342, 0.200]}, start: [0.102, 0.000]}   # box
  - {name: box4, shape: {box: [0.342, 0.342, 0.200]}, start: [-0.489, 0.000]}   # box
  - {name: box5, shape: {box: [0.342, 0.342, 0.200]}, start: [-0.882, 0.000]}   # box
  - {name: box6, shape: {box: [0.342, 0.342, 0.200]}, start: [-1.423, 0.000]}   # box
