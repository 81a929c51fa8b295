# corridor_test2_029: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000029: agent_radius=0.110 boxes=5 corridor=0.320x2.198
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_029
bounds: [-2.649, -1.860, 2.649, 1.860]
robot: robots/disc_agent_r110.urdf
agent_start: [2.407, 1.429]
object: {name: target, shape: {cylinder: [0.082, 0.200]}, start: [2.366, 0.570]}
goal: {center: [-2.184, 0.832], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.198, 1.700, 0.4]}, pose: [-0.150, 1.010]}
  - {shape: {box: [2.198, 1.700, 0.4]}, pose: [-0.150, -1.010]}
movables:
  - {name: box1, shape: {box: [0.260, 0.260, 0.200]}, start: [0.520, 0.000]}   # box
  - {name: box2, shape: {box: [0.260, 0.260, 0.200]}, start: [0.127, 0.000]}   # box
  - {name: box3, shape: {box: [0.260, 0.260, 0.200]}, start: [-0.240, 0.000]}   # box
  - {name: box4, shape: {box: [0.260, 0.260, 0.200]}, start: [-0.574, 0.000]}   # box
  - {name: box5, shape: {box: [0.260, 0.260, 0.200]}, start: [-0.903, 0.000]}   # box
