# clutter_test2_001: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000001: agent_radius=0.180 movables=19 room=4.741x3.931
# feasible by reference: reference: 6 blocker(s) parked; m6 to (0.26, 0.41); m15 to (0.21, 1.64); m10 to (-1.68, 0.87); m4 to (-0.70, -0.10); m11 to (0.36, -1.38); m2 to (1.36, 0.03)
name: clutter_test2_001
bounds: [-2.371, -1.966, 2.371, 1.966]
robot: robots/disc_agent_r180.urdf
agent_start: [1.781, 1.475]
object: {name: target, shape: {cylinder: [0.077, 0.200]}, start: [1.356, -1.015]}
goal: {center: [-1.541, 1.272], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.330, 0.198, 0.200]}, start: [-0.737, 0.927]}   # box
  - {name: m2, shape: {box: [0.137, 0.741, 0.200]}, start: [1.640, 0.032]}   # bar
  - {name: m3, shape: {compound: [{box: [0.345, 0.112, 0.200], pose: [-0.000, -0.116]}, {box: [0.112, 0.233, 0.200], pose: [0.116, 0.056]}]}, start: [0.659, 0.974]}   # ell
  - {name: m4, shape: {compound: [{box: [0.479, 0.117, 0.200], pose: [0.000, -0.181]}, {box: [0.117, 0.362, 0.200], pose: [-0.181, 0.059]}]}, start: [-1.096, -0.422]}   # ell
  - {name: m5, shape: {box: [0.104, 0.795, 0.200]}, start: [2.204, -1.526]}   # bar
  - {name: m6, shape: {cylinder: [0.095, 0.200]}, start: [0.100, -0.748]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.356, 0.098, 0.200], pose: [-0.000, 0.129]}, {box: [0.098, 0.258, 0.200], pose: [0.129, -0.049]}]}, start: [-1.766, -1.588]}   # ell
  - {name: m8, shape: {box: [0.253, 0.386, 0.200]}, start: [-1.883, -0.708]}   # box
  - {name: m9, shape: {box: [0.324, 0.158, 0.200]}, start: [1.045, 1.387]}   # box
  - {name: m10, shape: {box: [0.236, 0.378, 0.200]}, start: [-1.317, 0.869]}   # box
  - {name: m11, shape: {box: [0.350, 0.266, 0.200]}, start: [0.359, -1.100]}   # box
  - {name: m12, shape: {compound: [{box: [0.406, 0.099, 0.200], pose: [-0.000, 0.154]}, {box: [0.099, 0.307, 0.200], pose: [0.154, -0.050]}]}, start: [0.518, 1.669]}   # ell
  - {name: m13, shape: {box: [0.335, 0.217, 0.200]}, start: [1.207, -1.364]}   # box
  - {name: m14, shape: {cylinder: [0.121, 0.200]}, start: [0.482, -0.090]}   # cylinder
  - {name: m15, shape: {cylinder: [0.133, 0.200]}, start: [-1.190, -1.159]}   # cylinder
  - {name: m16, shape: {box: [0.614, 0.083, 0.200]}, start: [-0.078, -0.478]}   # bar
  - {name: m17, shape: {compound: [{box: [0.402, 0.118, 0.200], pose: [-0.000, -0.142]}, {box: [0.118, 0.284, 0.200], pose: [0.142, 0.059]}]}, start: [-0.412, 0.155]}   # ell
  - {name: m18, shape: {box: [0.084, 0.769, 0.200]}, start: [-2.075, 1.028]}   # bar
  - {name: m19, shape: {box: [0.230, 0.161, 0.200]}, start: [0.289, 1.002]}   # box
