# clutter_dev_003: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 3: agent_radius=0.180 movables=17 room=4.541x3.024
# feasible by reference: reference: 5 blocker(s) parked; m12 to (0.08, 0.51); m8 to (0.18, 0.90); m5 to (0.34, 1.26); m13 to (-0.13, -1.23); m4 to (-1.96, -1.08)
name: clutter_dev_003
bounds: [-2.271, -1.512, 2.271, 1.512]
robot: robots/disc_agent_r180.urdf
agent_start: [1.414, 0.542]
object: {name: target, shape: {cylinder: [0.096, 0.200]}, start: [1.291, -1.048]}
goal: {center: [-1.789, -0.870], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.340, 0.100, 0.200], pose: [-0.000, 0.120]}, {box: [0.100, 0.240, 0.200], pose: [0.120, -0.050]}]}, start: [-1.813, 0.861]}   # ell
  - {name: m2, shape: {cylinder: [0.128, 0.200]}, start: [0.437, 0.082]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.458, 0.089, 0.200], pose: [0.000, -0.185]}, {box: [0.089, 0.369, 0.200], pose: [-0.185, 0.045]}]}, start: [-0.753, 0.719]}   # ell
  - {name: m4, shape: {box: [0.250, 0.385, 0.200]}, start: [-1.118, -1.081]}   # box
  - {name: m5, shape: {cylinder: [0.162, 0.200]}, start: [0.542, -0.902]}   # cylinder
  - {name: m6, shape: {box: [0.339, 0.326, 0.200]}, start: [-0.895, -0.086]}   # box
  - {name: m7, shape: {box: [0.115, 0.556, 0.200]}, start: [1.781, 0.953]}   # bar
  - {name: m8, shape: {box: [0.245, 0.322, 0.200]}, start: [0.618, -0.419]}   # box
  - {name: m9, shape: {box: [0.358, 0.356, 0.200]}, start: [0.012, -0.061]}   # box
  - {name: m10, shape: {compound: [{box: [0.427, 0.093, 0.200], pose: [0.000, -0.167]}, {box: [0.093, 0.334, 0.200], pose: [-0.167, 0.047]}]}, start: [-1.787, -0.170]}   # ell
  - {name: m11, shape: {compound: [{box: [0.418, 0.088, 0.200], pose: [-0.000, -0.165]}, {box: [0.088, 0.330, 0.200], pose: [0.165, 0.044]}]}, start: [1.857, -0.107]}   # ell
  - {name: m12, shape: {cylinder: [0.194, 0.200]}, start: [1.003, 0.425]}   # cylinder
  - {name: m13, shape: {box: [0.481, 0.098, 0.200]}, start: [-0.128, -1.106]}   # bar
  - {name: m14, shape: {cylinder: [0.150, 0.200]}, start: [-0.420, 1.355]}   # cylinder
  - {name: m15, shape: {box: [0.203, 0.363, 0.200]}, start: [-1.196, 0.581]}   # box
  - {name: m16, shape: {box: [0.321, 0.174, 0.200]}, start: [2.048, 0.520]}   # box
  - {name: m17, shape: {compound: [{box: [0.307, 0.087, 0.200], pose: [0.000, 0.110]}, {box: [0.087, 0.220, 0.200], pose: [-0.110, -0.044]}]}, start: [-0.060, 1.295]}   # ell
