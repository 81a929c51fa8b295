# corridor_test_025: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000025: agent_radius=0.110 boxes=3 corridor=0.327x1.500
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_025
bounds: [-2.304, -1.518, 2.304, 1.518]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.768, -1.201]
object: {name: target, shape: {cylinder: [0.093, 0.200]}, start: [-1.667, -0.243]}
goal: {center: [1.789, -0.510], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.500, 1.355, 0.4]}, pose: [0.153, 0.840]}
  - {shape: {box: [1.500, 1.354, 0.4]}, pose: [0.153, -0.841]}
movables:
  - {name: box1, shape: {box: [0.267, 0.267, 0.200]}, start: [-0.334, -0.000]}   # box
  - {name: box2, shape: {box: [0.267, 0.267, 0.200]}, start: [0.127, -0.000]}   # box
  - {name: box3, shape: {box: [0.267, 0.267, 0.200]}, start: [0.478, -0.000]}   # box
