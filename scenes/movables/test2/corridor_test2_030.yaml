# corridor_test2_030: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000030: agent_radius=0.200 boxes=6 corridor=0.569x4.255
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_030
bounds: [-4.082, -2.912, 4.082, 2.912]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.465, 0.093]
object: {name: target, shape: {cylinder: [0.147, 0.200]}, start: [-3.686, -1.954]}
goal: {center: [3.309, -1.191], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.255, 2.627, 0.4]}, pose: [0.355, 1.598]}
  - {shape: {box: [4.255, 2.627, 0.4]}, pose: [0.355, -1.598]}
movables:
  - {name: box1, shape: {box: [0.509, 0.509, 0.200]}, start: [-1.267, -0.000]}   # box
  - {name: box2, shape: {box: [0.509, 0.509, 0.200]}, start: [-0.596, -0.000]}   # box
  - {name: box3, shape: {box: [0.509, 0.509, 0.200]}, start: [-0.019, -0.000]}   # box
  - {name: box4, shape: {box: [0.509, 0.509, 0.200]}, start: [0.669, -0.000]}   # box
  - {name: box5, shape: {box: [0.509, 0.509, 0.200]}, start: [1.297, -0.000]}   # box
  - {name: box6, shape: {box: [0.509, 0.509, 0.200]}, start: [1.969, -0.000]}   # box
