# corridor_test2_039: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000039: agent_radius=0.230 boxes=1 corridor=0.681x1.152
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_039
bounds: [-2.707, -1.922, 2.707, 1.922]
robot: robots/disc_agent_r230.urdf
agent_start: [2.252, 1.386]
object: {name: target, shape: {box: [0.410, 0.410, 0.200]}, start: [2.287, 0.359]}
goal: {center: [-1.611, -0.184], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.152, 1.581, 0.4]}, pose: [-0.410, 1.131]}
  - {shape: {box: [1.152, 1.580, 0.4]}, pose: [-0.410, -1.131]}
movables:
  - {name: box1, shape: {box: [0.621, 0.621, 0.200]}, start: [-0.349, -0.000]}   # box
