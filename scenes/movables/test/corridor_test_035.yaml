# corridor_test_035: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000035: agent_radius=0.210 boxes=2 corridor=0.608x1.624
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_035
bounds: [-2.826, -1.772, 2.826, 1.772]
robot: robots/disc_agent_r210.urdf
agent_start: [2.057, -0.683]
object: {name: target, shape: {box: [0.313, 0.313, 0.200]}, start: [2.112, -0.143]}
goal: {center: [-1.982, 0.787], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.624, 1.468, 0.4]}, pose: [-0.374, -1.038]}
  - {shape: {box: [1.624, 1.468, 0.4]}, pose: [-0.374, 1.038]}
movables:
  - {name: box1, shape: {box: [0.548, 0.548, 0.200]}, start: [0.049, 0.000]}   # box
  - {name: box2, shape: {box: [0.548, 0.548, 0.200]}, start: [-0.616, 0.000]}   # box
