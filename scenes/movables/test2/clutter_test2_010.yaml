# clutter_test2_010: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000017: agent_radius=0.110 movables=12 room=4.108x3.268
# feasible by reference: reference: 1 blocker(s) parked; m2 to (-0.52, -0.43)
name: clutter_test2_010
bounds: [-2.054, -1.634, 2.054, 1.634]
robot: robots/disc_agent_r110.urdf
agent_start: [1.683, 0.513]
object: {name: target, shape: {cylinder: [0.097, 0.200]}, start: [1.273, 0.856]}
goal: {center: [-1.111, 0.351], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.382, 0.356, 0.200]}, start: [0.300, -1.174]}   # box
  - {name: m2, shape: {box: [0.362, 0.307, 0.200]}, start: [-0.524, 0.291]}   # box
  - {name: m3, shape: {box: [0.281, 0.170, 0.200]}, start: [-1.510, 0.911]}   # box
  - {name: m4, shape: {box: [0.548, 0.098, 0.200]}, start: [0.642, -0.871]}   # bar
  - {name: m5, shape: {cylinder: [0.092, 0.200]}, start: [-1.504, 0.342]}   # cylinder
  - {name: m6, shape: {cylinder: [0.123, 0.200]}, start: [-1.318, -0.880]}   # cylinder
  - {name: m7, shape: {box: [0.631, 0.138, 0.200]}, start: [-0.152, -1.478]}   # bar
  - {name: m8, shape: {box: [0.327, 0.320, 0.200]}, start: [-1.251, -0.225]}   # box
  - {name: m9, shape: {box: [0.226, 0.172, 0.200]}, start: [1.296, 1.497]}   # box
  - {name: m10, shape: {box: [0.096, 0.520, 0.200]}, start: [1.268, 0.365]}   # bar
  - {name: m11, shape: {compound: [{box: [0.365, 0.114, 0.200], pose: [-0.000, 0.126]}, {box: [0.114, 0.251, 0.200], pose: [0.126, -0.057]}]}, start: [-1.017, 1.322]}   # ell
  - {name: m12, shape: {box: [0.332, 0.336, 0.200]}, start: [-1.623, -1.424]}   # box
