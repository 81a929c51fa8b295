# corridor_test_040: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000040: agent_radius=0.250 boxes=1 corridor=0.690x1.165
# feasible by construction: the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent behind it
name: corridor_test_040
bounds: [-2.798, -1.975, 2.798, 1.975]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.999, -1.309]
object: {name: target, shape: {cylinder: [0.216, 0.200]}, start: [-2.394, 0.735]}
goal: {center: [1.890, -1.343], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.165, 1.630, 0.4]}, pose: [0.415, -1.160]}
  - {shape: {box: [1.165, 1.630, 0.4]}, pose: [0.415, 1.160]}
movables:
  - {name: box1, shape: {box: [0.630, 0.630, 0.200]}, start: [0.410, 0.000]}   # box
