# clutter_test_013: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000016: agent_radius=0.220 movables=7 room=4.128x2.672
# feasible by reference: reference: 4 blocker(s) parked; m6 to (1.11, -0.47); m2 to (0.90, -0.73); m7 to (0.21, 0.62); m4 to (-1.60, -0.12)
name: clutter_test_013
bounds: [-2.064, -1.336, 2.064, 1.336]
robot: robots/disc_agent_r220.urdf
agent_start: [1.485, -0.844]
object: {name: target, shape: {box: [0.169, 0.169, 0.200]}, start: [1.419, 0.257]}
goal: {center: [-1.332, 0.232], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.412, 0.097, 0.200], pose: [-0.000, -0.157]}, {box: [0.097, 0.315, 0.200], pose: [0.157, 0.049]}]}, start: [-1.515, -0.995]}   # ell
  - {name: m2, shape: {box: [0.514, 0.084, 0.200]}, start: [1.785, -0.050]}   # bar
  - {name: m3, shape: {cylinder: [0.140, 0.200]}, start: [1.067, 0.748]}   # cylinder
  - {name: m4, shape: {box: [0.196, 0.353, 0.200]}, start: [-1.404, -0.118]}   # box
  - {name: m5, shape: {box: [0.516, 0.091, 0.200]}, start: [-0.291, -0.724]}   # bar
  - {name: m6, shape: {box: [0.127, 0.322, 0.200]}, start: [1.152, -0.308]}   # bar
  - {name: m7, shape: {compound: [{box: [0.495, 0.084, 0.200], pose: [-0.000, -0.206]}, {box: [0.084, 0.411, 0.200], pose: [0.206, 0.042]}]}, start: [0.213, 0.384]}   # ell
