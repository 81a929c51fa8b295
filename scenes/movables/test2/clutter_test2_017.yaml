# clutter_test2_017: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000024: agent_radius=0.170 movables=6 room=3.204x3.538
# feasible by reference: reference: 3 blocker(s) parked; m1 to (-1.40, -1.26); m4 to (0.79, -1.40); m6 to (0.23, 1.49)
name: clutter_test2_017
bounds: [-1.602, -1.769, 1.602, 1.769]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.973, 0.881]
object: {name: target, shape: {cylinder: [0.167, 0.200]}, start: [-1.029, -0.186]}
goal: {center: [0.928, 0.289], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.106, 0.200]}, start: [-1.123, 0.341]}   # cylinder
  - {name: m2, shape: {cylinder: [0.116, 0.200]}, start: [-0.762, -0.736]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.389, 0.085, 0.200], pose: [0.000, -0.152]}, {box: [0.085, 0.304, 0.200], pose: [-0.152, 0.043]}]}, start: [1.220, -0.914]}   # ell
  - {name: m4, shape: {box: [0.354, 0.397, 0.200]}, start: [0.914, -0.438]}   # box
  - {name: m5, shape: {compound: [{box: [0.472, 0.120, 0.200], pose: [0.000, 0.176]}, {box: [0.120, 0.352, 0.200], pose: [-0.176, -0.060]}]}, start: [1.122, 1.381]}   # ell
  - {name: m6, shape: {compound: [{box: [0.465, 0.118, 0.200], pose: [0.000, 0.174]}, {box: [0.118, 0.347, 0.200], pose: [-0.174, -0.059]}]}, start: [0.233, 0.526]}   # ell
