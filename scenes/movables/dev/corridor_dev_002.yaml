# corridor_dev_002: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 2: agent_radius=0.180 boxes=6 corridor=0.477x3.615
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_002
bounds: [-3.636, -2.550, 3.636, 2.550]
robot: robots/disc_agent_r180.urdf
agent_start: [-3.127, 0.351]
object: {name: target, shape: {box: [0.237, 0.237, 0.200]}, start: [-3.226, -0.920]}
goal: {center: [2.879, 1.438], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.615, 2.311, 0.4]}, pose: [0.308, -1.394]}
  - {shape: {box: [3.615, 2.311, 0.4]}, pose: [0.308, 1.394]}
movables:
  - {name: box1, shape: {box: [0.417, 0.417, 0.200]}, start: [-1.144, 0.000]}   # box
  - {name: box2, shape: {box: [0.417, 0.417, 0.200]}, start: [-0.597, 0.000]}   # box
  - {name: box3, shape: {box: [0.417, 0.417, 0.200]}, start: [-0.096, 0.000]}   # box
  - {name: box4, shape: {box: [0.417, 0.417, 0.200]}, start: [0.536, 0.000]}   # box
  - {name: box5, shape: {box: [0.417, 0.417, 0.200]}, start: [1.197, 0.000]}   # box
  - {name: box6, shape: {box: [0.417, 0.417, 0.200]}, start: [1.698, 0.000]}   # box
