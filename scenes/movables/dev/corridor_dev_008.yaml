# corridor_dev_008: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 8: agent_radius=0.140 boxes=2 corridor=0.418x1.370
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_008
bounds: [-2.344, -1.347, 2.344, 1.347]
robot: robots/disc_agent_r140.urdf
agent_start: [2.082, 0.445]
object: {name: target, shape: {box: [0.284, 0.284, 0.200]}, start: [1.663, 0.947]}
goal: {center: [-1.553, 0.475], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.370, 1.138, 0.4]}, pose: [-0.259, -0.778]}
  - {shape: {box: [1.370, 1.138, 0.4]}, pose: [-0.259, 0.778]}
movables:
  - {name: box1, shape: {box: [0.358, 0.358, 0.200]}, start: [-0.023, 0.000]}   # box
  - {name: box2, shape: {box: [0.358, 0.358, 0.200]}, start: [-0.494, 0.000]}   # box
