# corridor_test_006: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000006: agent_radius=0.150 boxes=2 corridor=0.396x1.242
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_006
bounds: [-2.289, -1.334, 2.289, 1.334]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.854, -0.711]
object: {name: target, shape: {box: [0.233, 0.233, 0.200]}, start: [-1.833, 1.053]}
goal: {center: [1.660, -0.131], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.242, 1.136, 0.4]}, pose: [0.268, 0.766]}
  - {shape: {box: [1.242, 1.136, 0.4]}, pose: [0.268, -0.766]}
movables:
  - {name: box1, shape: {box: [0.336, 0.336, 0.200]}, start: [0.056, 0.000]}   # box
  - {name: box2, shape: {box: [0.336, 0.336, 0.200]}, start: [0.458, 0.000]}   # box
