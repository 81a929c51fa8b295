# clutter_test2_035: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000044: agent_radius=0.170 movables=15 room=4.679x3.034
# feasible by reference: reference: 2 blocker(s) parked; m3 to (0.29, -1.11); m4 to (0.64, 1.17)
name: clutter_test2_035
bounds: [-2.340, -1.517, 2.340, 1.517]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.627, 0.894]
object: {name: target, shape: {cylinder: [0.091, 0.200]}, start: [-1.681, -0.219]}
goal: {center: [1.763, -0.625], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.150, 0.200]}, start: [1.829, -1.218]}   # cylinder
  - {name: m2, shape: {box: [0.111, 0.398, 0.200]}, start: [0.922, 0.837]}   # bar
  - {name: m3, shape: {box: [0.376, 0.113, 0.200]}, start: [-0.234, -0.190]}   # bar
  - {name: m4, shape: {box: [0.363, 0.356, 0.200]}, start: [0.837, -0.433]}   # box
  - {name: m5, shape: {box: [0.181, 0.283, 0.200]}, start: [2.039, 0.372]}   # box
  - {name: m6, shape: {cylinder: [0.196, 0.200]}, start: [1.325, -0.567]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.458, 0.109, 0.200], pose: [0.000, -0.175]}, {box: [0.109, 0.349, 0.200], pose: [-0.175, 0.055]}]}, start: [-0.399, 1.266]}   # ell
  - {name: m8, shape: {cylinder: [0.093, 0.200]}, start: [1.378, 1.083]}   # cylinder
  - {name: m9, shape: {cylinder: [0.124, 0.200]}, start: [-0.034, 0.660]}   # cylinder
  - {name: m10, shape: {box: [0.728, 0.148, 0.200]}, start: [-0.317, -0.547]}   # bar
  - {name: m11, shape: {box: [0.230, 0.217, 0.200]}, start: [-1.809, -0.531]}   # box
  - {name: m12, shape: {box: [0.202, 0.167, 0.200]}, start: [-0.424, -0.932]}   # box
  - {name: m13, shape: {cylinder: [0.090, 0.200]}, start: [1.619, -0.897]}   # cylinder
  - {name: m14, shape: {box: [0.257, 0.377, 0.200]}, start: [-0.953, -0.558]}   # box
  - {name: m15, shape: {compound: [{box: [0.410, 0.101, 0.200], pose: [-0.000, 0.154]}, {box: [0.101, 0.309, 0.200], pose: [0.154, -0.051]}]}, start: [1.274, 0.624]}   # ell
