# corridor_dev_004: movables dev problem of `regrasp scenes --family corridor --set dev`.
# corridor seed 4: agent_radius=0.100 boxes=2 corridor=0.284x0.986
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_dev_004
bounds: [-2.005, -1.066, 2.005, 1.066]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.767, -0.035]
object: {name: target, shape: {box: [0.126, 0.126, 0.200]}, start: [-1.470, 0.821]}
goal: {center: [1.312, 0.567], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.986, 0.924, 0.4]}, pose: [0.112, 0.604]}
  - {shape: {box: [0.986, 0.924, 0.4]}, pose: [0.112, -0.604]}
movables:
  - {name: box1, shape: {box: [0.224, 0.224, 0.200]}, start: [-0.021, 0.000]}   # box
  - {name: box2, shape: {box: [0.224, 0.224, 0.200]}, start: [0.263, 0.000]}   # box
