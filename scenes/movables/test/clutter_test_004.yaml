# clutter_test_004: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000007: agent_radius=0.220 movables=19 room=4.966x3.247
# feasible by reference: reference: 6 blocker(s) parked; m10 to (1.13, -1.34); m12 to (1.42, -1.32); m5 to (0.44, -1.17); m8 to (-0.77, 0.81); m17 to (-1.40, -0.25); m3 to (-1.66, 1.00)
name: clutter_test_004
bounds: [-2.483, -1.624, 2.483, 1.624]
robot: robots/disc_agent_r220.urdf
agent_start: [1.597, 0.739]
object: {name: target, shape: {cylinder: [0.111, 0.200]}, start: [1.477, 0.092]}
goal: {center: [-2.059, 0.386], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.293, 0.282, 0.200]}, start: [-1.739, -0.730]}   # box
  - {name: m2, shape: {box: [0.568, 0.091, 0.200]}, start: [-1.232, 1.296]}   # bar
  - {name: m3, shape: {box: [0.115, 0.630, 0.200]}, start: [-1.695, 0.845]}   # bar
  - {name: m4, shape: {box: [0.237, 0.206, 0.200]}, start: [-1.185, -0.603]}   # box
  - {name: m5, shape: {box: [0.335, 0.108, 0.200]}, start: [-0.157, 0.348]}   # bar
  - {name: m6, shape: {box: [0.146, 0.570, 0.200]}, start: [1.984, 1.140]}   # bar
  - {name: m7, shape: {box: [0.087, 0.402, 0.200]}, start: [2.149, -1.241]}   # bar
  - {name: m8, shape: {cylinder: [0.107, 0.200]}, start: [-0.769, 0.454]}   # cylinder
  - {name: m9, shape: {compound: [{box: [0.480, 0.081, 0.200], pose: [0.000, -0.199]}, {box: [0.081, 0.399, 0.200], pose: [-0.199, 0.041]}]}, start: [0.461, 1.330]}   # ell
  - {name: m10, shape: {box: [0.263, 0.377, 0.200]}, start: [1.091, 0.740]}   # box
  - {name: m11, shape: {box: [0.210, 0.178, 0.200]}, start: [-0.689, -0.176]}   # box
  - {name: m12, shape: {box: [0.255, 0.389, 0.200]}, start: [-0.136, -0.000]}   # box
  - {name: m13, shape: {box: [0.306, 0.243, 0.200]}, start: [0.812, -1.464]}   # box
  - {name: m14, shape: {box: [0.524, 0.111, 0.200]}, start: [-2.042, -1.229]}   # bar
  - {name: m15, shape: {compound: [{box: [0.411, 0.107, 0.200], pose: [0.000, 0.152]}, {box: [0.107, 0.304, 0.200], pose: [-0.152, -0.054]}]}, start: [-0.683, 1.155]}   # ell
  - {name: m16, shape: {compound: [{box: [0.477, 0.096, 0.200], pose: [-0.000, 0.191]}, {box: [0.096, 0.381, 0.200], pose: [0.191, -0.048]}]}, start: [-0.710, -0.731]}   # ell
  - {name: m17, shape: {box: [0.320, 0.341, 0.200]}, start: [-1.397, 0.034]}   # box
  - {name: m18, shape: {cylinder: [0.192, 0.200]}, start: [0.051, -1.116]}   # cylinder
  - {name: m19, shape: {cylinder: [0.133, 0.200]}, start: [1.680, -0.430]}   # cylinder
