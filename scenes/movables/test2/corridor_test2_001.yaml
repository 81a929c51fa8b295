# corridor_test2_001: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000001: agent_radius=0.160 boxes=6 corridor=0.445x3.532
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_001
bounds: [-3.499, -2.398, 3.499, 2.398]
robot: robots/disc_agent_r160.urdf
agent_start: [2.797, 1.606]
object: {name: target, shape: {cylinder: [0.098, 0.200]}, start: [3.008, -1.667]}
goal: {center: [-2.732, -1.434], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.532, 2.175, 0.4]}, pose: [-0.293, 1.310]}
  - {shape: {box: [3.532, 2.174, 0.4]}, pose: [-0.293, -1.310]}
movables:
  - {name: box1, shape: {box: [0.385, 0.385, 0.200]}, start: [1.082, -0.001]}   # box
  - {name: box2, shape: {box: [0.385, 0.385, 0.200]}, start: [0.534, -0.001]}   # box
  - {name: box3, shape: {box: [0.385, 0.385, 0.200]}, start: [-0.087, -0.001]}   # box
  - {name: box4, shape: {box: [0.385, 0.385, 0.200]}, start: [-0.531, -0.001]}   # box
  - {name: box5, shape: {box: [0.385, 0.385, 0.200]}, start: [-1.056, -0.001]}   # box
  - {name: box6, shape: {box: [0.385, 0.385, 0.200]}, start: [-1.577, -0.001]}   # box
