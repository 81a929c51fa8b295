# corridor_test2_033: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000033: agent_radius=0.250 boxes=4 corridor=0.739x3.625
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_033
bounds: [-4.052, -2.828, 4.052, 2.828]
robot: robots/disc_agent_r250.urdf
agent_start: [3.442, 1.988]
object: {name: target, shape: {box: [0.503, 0.503, 0.200]}, start: [3.526, -2.251]}
goal: {center: [-3.594, -1.570], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.625, 2.458, 0.4]}, pose: [-0.440, -1.598]}
  - {shape: {box: [3.625, 2.458, 0.4]}, pose: [-0.440, 1.599]}
movables:
  - {name: box1, shape: {box: [0.679, 0.679, 0.200]}, start: [0.869, 0.000]}   # box
  - {name: box2, shape: {box: [0.679, 0.679, 0.200]}, start: [-0.048, 0.000]}   # box
  - {name: box3, shape: {box: [0.679, 0.679, 0.200]}, start: [-0.795, 0.000]}   # box
  - {name: box4, shape: {box: [0.679, 0.679, 0.200]}, start: [-1.591, 0.000]}   # box
