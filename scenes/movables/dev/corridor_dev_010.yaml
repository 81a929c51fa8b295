# corridor_dev_010: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 10: agent_radius=0.100 boxes=5 corridor=0.265x2.134
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_010
bounds: [-2.570, -1.648, 2.570, 1.648]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.927, 1.358]
object: {name: target, shape: {cylinder: [0.057, 0.200]}, start: [-1.947, -0.464]}
goal: {center: [2.007, -0.853], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.134, 1.515, 0.4]}, pose: [0.102, 0.890]}
  - {shape: {box: [2.134, 1.514, 0.4]}, pose: [0.102, -0.890]}
movables:
  - {name: box1, shape: {box: [0.205, 0.205, 0.200]}, start: [-0.628, -0.000]}   # box
  - {name: box2, shape: {box: [0.205, 0.205, 0.200]}, start: [-0.222, -0.000]}   # box
  - {name: box3, shape: {box: [0.205, 0.205, 0.200]}, start: [0.046, -0.000]}   # box
  - {name: box4, shape: {box: [0.205, 0.205, 0.200]}, start: [0.386, -0.000]}   # box
  - {name: box5, shape: {box: [0.205, 0.205, 0.200]}, start: [0.753, -0.000]}   # box
