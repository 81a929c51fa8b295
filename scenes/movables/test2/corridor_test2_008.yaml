# corridor_test2_008: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000008: agent_radius=0.150 boxes=4 corridor=0.416x2.478
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_008
bounds: [-2.917, -1.820, 2.917, 1.820]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.566, -0.455]
object: {name: target, shape: {box: [0.213, 0.213, 0.200]}, start: [-2.499, 0.254]}
goal: {center: [2.274, 0.764], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.478, 1.612, 0.4]}, pose: [0.278, 1.014]}
  - {shape: {box: [2.478, 1.612, 0.4]}, pose: [0.278, -1.014]}
movables:
  - {name: box1, shape: {box: [0.356, 0.356, 0.200]}, start: [-0.649, 0.000]}   # box
  - {name: box2, shape: {box: [0.356, 0.356, 0.200]}, start: [-0.064, 0.000]}   # box
  - {name: box3, shape: {box: [0.356, 0.356, 0.200]}, start: [0.441, 0.000]}   # box
  - {name: box4, shape: {box: [0.356, 0.356, 0.200]}, start: [1.022, 0.000]}   # box
