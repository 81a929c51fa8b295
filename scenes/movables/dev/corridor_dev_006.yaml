# corridor_dev_006: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 6: agent_radius=0.250 boxes=4 corridor=0.735x3.401
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_006
bounds: [-3.938, -2.818, 3.938, 2.818]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.395, 2.157]
object: {name: target, shape: {box: [0.479, 0.479, 0.200]}, start: [-3.200, -2.263]}
goal: {center: [3.394, 0.032], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.401, 2.450, 0.4]}, pose: [0.437, 1.592]}
  - {shape: {box: [3.401, 2.449, 0.4]}, pose: [0.437, -1.593]}
movables:
  - {name: box1, shape: {box: [0.675, 0.675, 0.200]}, start: [-0.802, -0.001]}   # box
  - {name: box2, shape: {box: [0.675, 0.675, 0.200]}, start: [0.068, -0.001]}   # box
  - {name: box3, shape: {box: [0.675, 0.675, 0.200]}, start: [0.816, -0.001]}   # box
  - {name: box4, shape: {box: [0.675, 0.675, 0.200]}, start: [1.576, -0.001]}   # box
