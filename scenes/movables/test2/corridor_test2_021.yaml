# corridor_test2_021: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000021: agent_radius=0.160 boxes=6 corridor=0.422x3.605
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_021
bounds: [-3.524, -2.317, 3.524, 2.317]
robot: robots/disc_agent_r160.urdf
agent_start: [-2.878, 1.061]
object: {name: target, shape: {cylinder: [0.113, 0.200]}, start: [-2.928, 1.855]}
goal: {center: [2.808, -1.568], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.605, 2.106, 0.4]}, pose: [0.281, -1.264]}
  - {shape: {box: [3.605, 2.106, 0.4]}, pose: [0.281, 1.264]}
movables:
  - {name: box1, shape: {box: [0.362, 0.362, 0.200]}, start: [-1.180, 0.000]}   # box
  - {name: box2, shape: {box: [0.362, 0.362, 0.200]}, start: [-0.609, 0.000]}   # box
  - {name: box3, shape: {box: [0.362, 0.362, 0.200]}, start: [-0.069, 0.000]}   # box
  - {name: box4, shape: {box: [0.362, 0.362, 0.200]}, start: [0.526, 0.000]}   # box
  - {name: box5, shape: {box: [0.362, 0.362, 0.200]}, start: [1.129, 0.000]}   # box
  - {name: box6, shape: {box: [0.362, 0.362, 0.200]}, start: [1.590, 0.000]}   # box
