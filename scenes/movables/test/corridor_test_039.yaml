# corridor_test_039: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000039: agent_radius=0.240 boxes=2 corridor=0.672x1.851
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_039
bounds: [-3.092, -1.928, 3.092, 1.928]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.335, 1.216]
object: {name: target, shape: {box: [0.449, 0.449, 0.200]}, start: [-2.460, -1.192]}
goal: {center: [2.624, -1.028], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.851, 1.592, 0.4]}, pose: [0.406, 1.132]}
  - {shape: {box: [1.851, 1.592, 0.4]}, pose: [0.406, -1.132]}
movables:
  - {name: box1, shape: {box: [0.612, 0.612, 0.200]}, start: [0.058, 0.000]}   # box
  - {name: box2, shape: {box: [0.612, 0.612, 0.200]}, start: [0.847, 0.000]}   # box
