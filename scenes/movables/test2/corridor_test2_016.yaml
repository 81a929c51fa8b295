# corridor_test2_016: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000016: agent_radius=0.150 boxes=5 corridor=0.402x3.057
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_016
bounds: [-3.200, -2.227, 3.200, 2.227]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.516, 0.219]
object: {name: target, shape: {box: [0.209, 0.209, 0.200]}, start: [-2.777, -0.351]}
goal: {center: [2.469, 1.706], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.057, 2.026, 0.4]}, pose: [0.271, 1.214]}
  - {shape: {box: [3.057, 2.026, 0.4]}, pose: [0.271, -1.214]}
movables:
  - {name: box1, shape: {box: [0.342, 0.342, 0.200]}, start: [-0.791, 0.000]}   # box
  - {name: box2, shape: {box: [0.342, 0.342, 0.200]}, start: [-0.203, 0.000]}   # box
  - {name: box3, shape: {box: [0.342, 0.342, 0.200]}, start: [0.346, 0.000]}   # box
  - {name: box4, shape: {box: [0.342, 0.342, 0.200]}, start: [0.828, 0.000]}   # box
  - {name: box5, shape: {box: [0.342, 0.342, 0.200]}, start: [1.297, 0.000]}   # box
