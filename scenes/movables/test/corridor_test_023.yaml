# corridor_test_023: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000023: agent_radius=0.120 boxes=6 corridor=0.315x2.616
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_023
bounds: [-2.876, -1.863, 2.876, 1.863]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.396, 0.197]
object: {name: target, shape: {box: [0.184, 0.184, 0.200]}, start: [-2.494, -1.341]}
goal: {center: [2.306, -0.468], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.616, 1.706, 0.4]}, pose: [0.167, -1.010]}
  - {shape: {box: [2.616, 1.704, 0.4]}, pose: [0.167, 1.010]}
movables:
  - {name: box1, shape: {box: [0.255, 0.255, 0.200]}, start: [-0.776, 0.000]}   # box
  - {name: box2, shape: {box: [0.255, 0.255, 0.200]}, start: [-0.457, 0.000]}   # box
  - {name: box3, shape: {box: [0.255, 0.255, 0.200]}, start: [-0.114, 0.000]}   # box
  - {name: box4, shape: {box: [0.255, 0.255, 0.200]}, start: [0.252, 0.000]}   # box
  - {name: box5, shape: {box: [0.255, 0.255, 0.200]}, start: [0.733, 0.000]}   # box
  - {name: box6, shape: {box: [0.255, 0.255, 0.200]}, start: [1.067, 0.000]}   # box
