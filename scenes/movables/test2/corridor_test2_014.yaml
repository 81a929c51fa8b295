# corridor_test2_014: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000014: agent_radius=0.250 boxes=3 corridor=0.679x2.693
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test2_014
bounds: [-3.556, -2.678, 3.556, 2.678]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.161, 0.278]
object: {name: target, shape: {box: [0.424, 0.424, 0.200]}, start: [-3.141, -1.696]}
goal: {center: [2.604, 0.623], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.693, 2.338, 0.4]}, pose: [0.410, 1.508]}
  - {shape: {box: [2.693, 2.338, 0.4]}, pose: [0.410, -1.509]}
movables:
  - {name: box1, shape: {box: [0.619, 0.619, 0.200]}, start: [-0.378, -0.000]}   # box
  - {name: box2, shape: {box: [0.619, 0.619, 0.200]}, start: [0.403, -0.000]}   # box
  - {name: box3, shape: {box: [0.619, 0.619, 0.200]}, start: [1.191, -0.000]}   # box
