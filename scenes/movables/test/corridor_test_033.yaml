# corridor_test_033: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000033: agent_radius=0.180 boxes=6 corridor=0.453x3.502
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_033
bounds: [-3.568, -2.466, 3.568, 2.466]
robot: robots/disc_agent_r180.urdf
agent_start: [3.250, -0.880]
object: {name: target, shape: {box: [0.199, 0.199, 0.200]}, start: [2.920, 0.692]}
goal: {center: [-2.942, 1.185], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.502, 2.240, 0.4]}, pose: [-0.297, 1.346]}
  - {shape: {box: [3.502, 2.238, 0.4]}, pose: [-0.297, -1.346]}
movables:
  - {name: box1, shape: {box: [0.393, 0.393, 0.200]}, start: [1.022, -0.001]}   # box
  - {name: box2, shape: {box: [0.393, 0.393, 0.200]}, start: [0.439, -0.001]}   # box
  - {name: box3, shape: {box: [0.393, 0.393, 0.200]}, start: [-0.040, -0.001]}   # box
  - {name: box4, shape: {box: [0.393, 0.393, 0.200]}, start: [-0.563, -0.001]}   # box
  - {name: box5, shape: {box: [0.393, 0.393, 0.200]}, start: [-1.104, -0.001]}   # box
  - {name: box6, shape: {box: [0.393, 0.393, 0.200]}, start: [-1.598, -0.001]}   # box
