# corridor_test_014: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000014: agent_radius=0.250 boxes=6 corridor=0.693x4.972
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_014
bounds: [-4.703, -3.446, 4.703, 3.446]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.069, -1.970]
object: {name: target, shape: {cylinder: [0.180, 0.200]}, start: [-3.877, 1.939]}
goal: {center: [3.878, 2.114], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.972, 3.100, 0.4]}, pose: [0.417, -1.896]}
  - {shape: {box: [4.972, 3.099, 0.4]}, pose: [0.417, 1.896]}
movables:
  - {name: box1, shape: {box: [0.633, 0.633, 0.200]}, start: [-1.574, 0.001]}   # box
  - {name: box2, shape: {box: [0.633, 0.633, 0.200]}, start: [-0.849, 0.001]}   # box
  - {name: box3, shape: {box: [0.633, 0.633, 0.200]}, start: [-0.002, 0.001]}   # box
  - {name: box4, shape: {box: [0.633, 0.633, 0.200]}, start: [0.714, 0.001]}   # box
  - {name: box5, shape: {box: [0.633, 0.633, 0.200]}, start: [1.539, 0.001]}   # box
  - {name: box6, shape: {box: [0.633, 0.633, 0.200]}, start: [2.396, 0.001]}   # box
