# clutter_test2_013: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000020: agent_radius=0.120 movables=7 room=4.707x2.864
# feasible by reference: reference: 2 blocker(s) parked; m4 to (0.04, 1.01); m1 to (-1.42, -0.24)
name: clutter_test2_013
bounds: [-2.354, -1.432, 2.354, 1.432]
robot: robots/disc_agent_r120.urdf
agent_start: [1.200, 0.496]
object: {name: target, shape: {box: [0.336, 0.336, 0.200]}, start: [1.275, -0.591]}
goal: {center: [-1.220, 0.538], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.126, 0.665, 0.200]}, start: [-0.978, -0.237]}   # bar
  - {name: m2, shape: {box: [0.299, 0.348, 0.200]}, start: [-0.449, 0.644]}   # box
  - {name: m3, shape: {cylinder: [0.125, 0.200]}, start: [0.180, 0.257]}   # cylinder
  - {name: m4, shape: {compound: [{box: [0.324, 0.120, 0.200], pose: [-0.000, 0.102]}, {box: [0.120, 0.204, 0.200], pose: [0.102, -0.060]}]}, start: [0.517, -0.554]}   # ell
  - {name: m5, shape: {box: [0.137, 0.350, 0.200]}, start: [-1.680, 0.408]}   # bar
  - {name: m6, shape: {cylinder: [0.178, 0.200]}, start: [1.548, 1.203]}   # cylinder
  - {name: m7, shape: {box: [0.742, 0.147, 0.200]}, start: [-1.730, -1.106]}   # bar
