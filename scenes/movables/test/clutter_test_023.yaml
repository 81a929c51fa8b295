# clutter_test_023: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000030: agent_radius=0.240 movables=12 room=4.320x3.057
# feasible by reference: reference: 5 blocker(s) parked; m4 to (0.31, -0.74); m5 to (-0.06, -0.73); m6 to (0.78, -0.89); m12 to (1.17, -1.03); m11 to (-1.55, 1.26)
name: clutter_test_023
bounds: [-2.160, -1.529, 2.160, 1.529]
robot: robots/disc_agent_r240.urdf
agent_start: [1.293, 0.172]
object: {name: target, shape: {cylinder: [0.158, 0.200]}, start: [1.522, 0.900]}
goal: {center: [-1.754, 0.332], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.150, 0.200]}, start: [-1.542, -1.023]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.400, 0.081, 0.200], pose: [-0.000, -0.160]}, {box: [0.081, 0.319, 0.200], pose: [0.160, 0.041]}]}, start: [-0.093, 1.309]}   # ell
  - {name: m3, shape: {box: [0.266, 0.376, 0.200]}, start: [1.989, -1.206]}   # box
  - {name: m4, shape: {box: [0.180, 0.245, 0.200]}, start: [0.310, 0.944]}   # box
  - {name: m5, shape: {box: [0.273, 0.252, 0.200]}, start: [-0.062, 0.871]}   # box
  - {name: m6, shape: {cylinder: [0.091, 0.200]}, start: [-0.980, 0.266]}   # cylinder
  - {name: m7, shape: {box: [0.147, 0.438, 0.200]}, start: [-0.454, -0.921]}   # bar
  - {name: m8, shape: {box: [0.205, 0.220, 0.200]}, start: [1.014, -0.543]}   # box
  - {name: m9, shape: {cylinder: [0.110, 0.200]}, start: [1.989, 0.137]}   # cylinder
  - {name: m10, shape: {cylinder: [0.091, 0.200]}, start: [-0.901, -0.655]}   # cylinder
  - {name: m11, shape: {box: [0.345, 0.287, 0.200]}, start: [-1.555, 0.903]}   # box
  - {name: m12, shape: {box: [0.217, 0.173, 0.200]}, start: [-1.190, 0.653]}   # box
