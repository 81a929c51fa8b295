# clutter_test_036: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000049: agent_radius=0.180 movables=5 room=4.355x2.543
# feasible by reference: reference: 2 blocker(s) parked; m5 to (-0.07, 0.91); m4 to (0.36, 0.09)
name: clutter_test_036
bounds: [-2.178, -1.272, 2.178, 1.272]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.233, 0.121]
object: {name: target, shape: {cylinder: [0.084, 0.200]}, start: [-1.664, -0.478]}
goal: {center: [1.703, 0.262], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.097, 0.200]}, start: [0.382, 1.159]}   # cylinder
  - {name: m2, shape: {cylinder: [0.130, 0.200]}, start: [-0.448, 0.020]}   # cylinder
  - {name: m3, shape: {box: [0.290, 0.245, 0.200]}, start: [0.773, 0.644]}   # box
  - {name: m4, shape: {box: [0.125, 0.684, 0.200]}, start: [0.276, -0.426]}   # bar
  - {name: m5, shape: {cylinder: [0.134, 0.200]}, start: [-0.672, -0.813]}   # cylinder
