# corridor_test2_028: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000028: agent_radius=0.190 boxes=4 corridor=0.519x2.831
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_028
bounds: [-3.305, -2.158, 3.305, 2.158]
robot: robots/disc_agent_r190.urdf
agent_start: [-2.961, -0.752]
object: {name: target, shape: {cylinder: [0.175, 0.200]}, start: [-2.935, 0.593]}
goal: {center: [2.851, 1.479], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.831, 1.898, 0.4]}, pose: [0.329, -1.208]}
  - {shape: {box: [2.831, 1.898, 0.4]}, pose: [0.329, 1.209]}
movables:
  - {name: box1, shape: {box: [0.459, 0.459, 0.200]}, start: [-0.650, 0.000]}   # box
  - {name: box2, shape: {box: [0.459, 0.459, 0.200]}, start: [-0.013, 0.000]}   # box
  - {name: box3, shape: {box: [0.459, 0.459, 0.200]}, start: [0.591, 0.000]}   # box
  - {name: box4, shape: {box: [0.459, 0.459, 0.200]}, start: [1.231, 0.000]}   # box
