# clutter_test2_018: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000025: agent_radius=0.120 movables=10 room=3.875x2.797
# feasible by reference: reference: 2 blocker(s) parked; m3 to (0.09, -0.48); m5 to (-0.41, -0.76)
name: clutter_test2_018
bounds: [-1.938, -1.399, 1.938, 1.399]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.244, -0.505]
object: {name: target, shape: {cylinder: [0.144, 0.200]}, start: [-1.218, 0.686]}
goal: {center: [1.128, -0.382], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.368, 0.374, 0.200]}, start: [1.393, -0.505]}   # box
  - {name: m2, shape: {box: [0.735, 0.145, 0.200]}, start: [-0.317, 1.267]}   # bar
  - {name: m3, shape: {compound: [{box: [0.323, 0.084, 0.200], pose: [0.000, 0.120]}, {box: [0.084, 0.239, 0.200], pose: [-0.120, -0.042]}]}, start: [0.493, 0.238]}   # ell
  - {name: m4, shape: {compound: [{box: [0.328, 0.096, 0.200], pose: [-0.000, -0.116]}, {box: [0.096, 0.232, 0.200], pose: [0.116, 0.048]}]}, start: [-0.889, -0.378]}   # ell
  - {name: m5, shape: {cylinder: [0.162, 0.200]}, start: [0.873, 0.162]}   # cylinder
  - {name: m6, shape: {box: [0.306, 0.274, 0.200]}, start: [0.515, -1.186]}   # box
  - {name: m7, shape: {box: [0.114, 0.404, 0.200]}, start: [0.256, 1.074]}   # bar
  - {name: m8, shape: {box: [0.172, 0.157, 0.200]}, start: [0.894, -0.895]}   # box
  - {name: m9, shape: {compound: [{box: [0.311, 0.084, 0.200], pose: [0.000, 0.113]}, {box: [0.084, 0.227, 0.200], pose: [-0.113, -0.042]}]}, start: [-1.671, -0.163]}   # ell
  - {name: m10, shape: {cylinder: [0.186, 0.200]}, start: [-0.361, -0.019]}   # cylinder
