# clutter_test2_015: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000022: agent_radius=0.190 movables=15 room=4.441x3.882
# feasible by reference: reference: 2 blocker(s) parked; m5 to (0.94, 0.60); m10 to (-1.26, 0.81)
name: clutter_test2_015
bounds: [-2.221, -1.941, 2.221, 1.941]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.257, -0.580]
object: {name: target, shape: {cylinder: [0.161, 0.200]}, start: [-1.470, -1.197]}
goal: {center: [1.198, -1.401], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.690, 0.080, 0.200]}, start: [0.179, 1.868]}   # bar
  - {name: m2, shape: {cylinder: [0.091, 0.200]}, start: [2.083, 1.353]}   # cylinder
  - {name: m3, shape: {box: [0.362, 0.103, 0.200]}, start: [1.853, -0.225]}   # bar
  - {name: m4, shape: {compound: [{box: [0.416, 0.092, 0.200], pose: [-0.000, 0.162]}, {box: [0.092, 0.324, 0.200], pose: [0.162, -0.046]}]}, start: [-1.939, -0.717]}   # ell
  - {name: m5, shape: {box: [0.283, 0.192, 0.200]}, start: [-0.063, -1.235]}   # box
  - {name: m6, shape: {cylinder: [0.183, 0.200]}, start: [0.270, -0.097]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.310, 0.118, 0.200], pose: [-0.000, -0.096]}, {box: [0.118, 0.192, 0.200], pose: [0.096, 0.059]}]}, start: [1.382, -1.390]}   # ell
  - {name: m8, shape: {cylinder: [0.170, 0.200]}, start: [-1.588, 1.324]}   # cylinder
  - {name: m9, shape: {compound: [{box: [0.456, 0.099, 0.200], pose: [0.000, -0.179]}, {box: [0.099, 0.357, 0.200], pose: [-0.179, 0.050]}]}, start: [-1.793, -1.657]}   # ell
  - {name: m10, shape: {box: [0.728, 0.086, 0.200]}, start: [1.021, -0.752]}   # bar
  - {name: m11, shape: {box: [0.135, 0.485, 0.200]}, start: [-1.904, 0.839]}   # bar
  - {name: m12, shape: {cylinder: [0.095, 0.200]}, start: [1.766, 1.341]}   # cylinder
  - {name: m13, shape: {cylinder: [0.135, 0.200]}, start: [-0.876, 0.392]}   # cylinder
  - {name: m14, shape: {cylinder: [0.113, 0.200]}, start: [-0.692, -0.037]}   # cylinder
  - {name: m15, shape: {compound: [{box: [0.469, 0.091, 0.200], pose: [0.000, -0.189]}, {box: [0.091, 0.378, 0.200], pose: [-0.189, 0.046]}]}, start: [1.361, 0.574]}   # ell
