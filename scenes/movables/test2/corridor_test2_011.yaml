# corridor_test2_011: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000011: agent_radius=0.230 boxes=2 corridor=0.633x1.940
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_011
bounds: [-3.077, -1.850, 3.077, 1.850]
robot: robots/disc_agent_r230.urdf
agent_start: [2.380, 0.401]
object: {name: target, shape: {box: [0.397, 0.397, 0.200]}, start: [2.524, -0.563]}
goal: {center: [-2.491, 0.731], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.940, 1.534, 0.4]}, pose: [-0.387, 1.083]}
  - {shape: {box: [1.940, 1.532, 0.4]}, pose: [-0.387, -1.083]}
movables:
  - {name: box1, shape: {box: [0.573, 0.573, 0.200]}, start: [0.015, -0.001]}   # box
  - {name: box2, shape: {box: [0.573, 0.573, 0.200]}, start: [-0.772, -0.001]}   # box
