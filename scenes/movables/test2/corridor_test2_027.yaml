# corridor_test2_027: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000027: agent_radius=0.210 boxes=5 corridor=0.626x3.733
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_027
bounds: [-3.890, -3.131, 3.890, 3.131]
robot: robots/disc_agent_r210.urdf
agent_start: [3.212, -1.186]
object: {name: target, shape: {cylinder: [0.153, 0.200]}, start: [3.350, -2.468]}
goal: {center: [-3.008, -0.811], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.733, 2.818, 0.4]}, pose: [-0.383, -1.722]}
  - {shape: {box: [3.733, 2.818, 0.4]}, pose: [-0.383, 1.722]}
movables:
  - {name: box1, shape: {box: [0.566, 0.566, 0.200]}, start: [0.944, 0.000]}   # box
  - {name: box2, shape: {box: [0.566, 0.566, 0.200]}, start: [0.207, 0.000]}   # box
  - {name: box3, shape: {box: [0.566, 0.566, 0.200]}, start: [-0.455, 0.000]}   # box
  - {name: box4, shape: {box: [0.566, 0.566, 0.200]}, start: [-1.117, 0.000]}   # box
  - {name: box5, shape: {box: [0.566, 0.566, 0.200]}, start: [-1.766, 0.000]}   # box
