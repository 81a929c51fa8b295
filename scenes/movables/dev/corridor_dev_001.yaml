# corridor_dev_001: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 1: agent_radius=0.220 boxes=5 corridor=0.641x4.049
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_001
bounds: [-4.095, -3.204, 4.095, 3.204]
robot: robots/disc_agent_r220.urdf
agent_start: [-3.382, -1.875]
object: {name: target, shape: {cylinder: [0.164, 0.200]}, start: [-3.457, 0.463]}
goal: {center: [3.518, 1.761], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.049, 2.884, 0.4]}, pose: [0.391, -1.762]}
  - {shape: {box: [4.049, 2.882, 0.4]}, pose: [0.391, 1.762]}
movables:
  - {name: box1, shape: {box: [0.581, 0.581, 0.200]}, start: [-1.098, 0.001]}   # box
  - {name: box2, shape: {box: [0.581, 0.581, 0.200]}, start: [-0.413, 0.001]}   # box
  - {name: box3, shape: {box: [0.581, 0.581, 0.200]}, start: [0.394, 0.001]}   # box
  - {name: box4, shape: {box: [0.581, 0.581, 0.200]}, start: [1.128, 0.001]}   # box
  - {name: box5, shape: {box: [0.581, 0.581, 0.200]}, start: [1.876, 0.001]}   # box
