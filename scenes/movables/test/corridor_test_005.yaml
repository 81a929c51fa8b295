# corridor_test_005: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000005: agent_radius=0.130 boxes=1 corridor=0.387x0.837
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_005
bounds: [-2.042, -1.281, 2.042, 1.281]
robot: robots/disc_agent_r130.urdf
agent_start: [1.500, 0.891]
object: {name: target, shape: {cylinder: [0.125, 0.200]}, start: [1.399, 0.486]}
goal: {center: [-1.523, 0.222], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.837, 1.087, 0.4]}, pose: [-0.224, 0.737]}
  - {shape: {box: [0.837, 1.087, 0.4]}, pose: [-0.224, -0.737]}
movables:
  - {name: box1, shape: {box: [0.327, 0.327, 0.200]}, start: [-0.153, -0.000]}   # box
