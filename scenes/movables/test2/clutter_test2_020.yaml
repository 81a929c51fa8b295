# clutter_test2_020: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000027: agent_radius=0.220 movables=6 room=4.041x2.690
# feasible by reference: reference: 3 blocker(s) parked; m5 to (-0.96, 0.89); m3 to (0.66, 0.96); m2 to (1.45, -0.41)
name: clutter_test2_020
bounds: [-2.021, -1.345, 2.021, 1.345]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.519, -0.440]
object: {name: target, shape: {box: [0.175, 0.175, 0.200]}, start: [-1.407, 0.558]}
goal: {center: [1.274, 0.157], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.426, 0.095, 0.200], pose: [-0.000, -0.165]}, {box: [0.095, 0.331, 0.200], pose: [0.165, 0.048]}]}, start: [1.603, 0.916]}   # ell
  - {name: m2, shape: {box: [0.090, 0.714, 0.200]}, start: [1.329, -0.410]}   # bar
  - {name: m3, shape: {box: [0.083, 0.510, 0.200]}, start: [0.657, 0.444]}   # bar
  - {name: m4, shape: {compound: [{box: [0.371, 0.095, 0.200], pose: [0.000, 0.138]}, {box: [0.095, 0.276, 0.200], pose: [-0.138, -0.048]}]}, start: [1.746, 0.319]}   # ell
  - {name: m5, shape: {compound: [{box: [0.392, 0.107, 0.200], pose: [0.000, 0.143]}, {box: [0.107, 0.285, 0.200], pose: [-0.143, -0.054]}]}, start: [-0.963, 0.533]}   # ell
  - {name: m6, shape: {compound: [{box: [0.461, 0.091, 0.200], pose: [0.000, -0.185]}, {box: [0.091, 0.370, 0.200], pose: [-0.185, 0.046]}]}, start: [-0.468, 1.009]}   # ell
