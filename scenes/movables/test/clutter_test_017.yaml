# clutter_test_017: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000022: agent_radius=0.180 movables=14 room=3.066x3.231
# feasible by reference: reference: 4 blocker(s) parked; m2 to (0.32, -0.58); m5 to (1.06, -0.76); m10 to (0.20, -0.30); m6 to (0.50, -0.30)
name: clutter_test_017
bounds: [-1.533, -1.616, 1.533, 1.616]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.032, 1.112]
object: {name: target, shape: {box: [0.220, 0.220, 0.200]}, start: [-0.975, 0.577]}
goal: {center: [0.799, 0.886], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.189, 0.202, 0.200]}, start: [0.285, 1.189]}   # box
  - {name: m2, shape: {box: [0.354, 0.109, 0.200]}, start: [-0.401, 0.704]}   # bar
  - {name: m3, shape: {cylinder: [0.098, 0.200]}, start: [-0.753, -0.760]}   # cylinder
  - {name: m4, shape: {cylinder: [0.091, 0.200]}, start: [1.307, -0.791]}   # cylinder
  - {name: m5, shape: {box: [0.131, 0.567, 0.200]}, start: [0.819, 0.243]}   # bar
  - {name: m6, shape: {box: [0.274, 0.172, 0.200]}, start: [0.576, 1.342]}   # box
  - {name: m7, shape: {cylinder: [0.115, 0.200]}, start: [0.108, -1.279]}   # cylinder
  - {name: m8, shape: {box: [0.123, 0.666, 0.200]}, start: [-1.348, -0.153]}   # bar
  - {name: m9, shape: {box: [0.386, 0.244, 0.200]}, start: [-0.340, -0.062]}   # box
  - {name: m10, shape: {cylinder: [0.091, 0.200]}, start: [-0.083, 0.697]}   # cylinder
  - {name: m11, shape: {box: [0.125, 0.569, 0.200]}, start: [1.376, -0.054]}   # bar
  - {name: m12, shape: {compound: [{box: [0.331, 0.102, 0.200], pose: [0.000, -0.115]}, {box: [0.102, 0.229, 0.200], pose: [-0.115, 0.051]}]}, start: [0.532, -1.108]}   # ell
  - {name: m13, shape: {compound: [{box: [0.436, 0.096, 0.200], pose: [0.000, -0.170]}, {box: [0.096, 0.340, 0.200], pose: [-0.170, 0.048]}]}, start: [-0.289, -1.128]}   # ell
  - {name: m14, shape: {compound: [{box: [0.359, 0.087, 0.200], pose: [-0.000, -0.136]}, {box: [0.087, 0.272, 0.200], pose: [0.136, 0.044]}]}, start: [-0.105, -0.460]}   # ell
