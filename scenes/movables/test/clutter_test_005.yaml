# clutter_test_005: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000008: agent_radius=0.130 movables=6 room=3.343x2.937
# feasible by reference: reference: 4 blocker(s) parked; m4 to (0.12, -1.30); m2 to (-0.51, -0.05); m3 to (-0.51, 1.36); m1 to (0.67, 0.49)
name: clutter_test_005
bounds: [-1.672, -1.469, 1.672, 1.469]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.019, -1.212]
object: {name: target, shape: {cylinder: [0.099, 0.200]}, start: [-0.926, 1.096]}
goal: {center: [1.130, -0.547], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.399, 0.355, 0.200]}, start: [0.792, 0.489]}   # box
  - {name: m2, shape: {compound: [{box: [0.483, 0.107, 0.200], pose: [-0.000, -0.188]}, {box: [0.107, 0.376, 0.200], pose: [0.188, 0.054]}]}, start: [-0.587, -0.051]}   # ell
  - {name: m3, shape: {box: [0.381, 0.204, 0.200]}, start: [-0.508, 1.037]}   # box
  - {name: m4, shape: {compound: [{box: [0.307, 0.107, 0.200], pose: [0.000, 0.100]}, {box: [0.107, 0.200, 0.200], pose: [-0.100, -0.054]}]}, start: [0.599, 0.940]}   # ell
  - {name: m5, shape: {box: [0.299, 0.281, 0.200]}, start: [0.590, -1.142]}   # box
  - {name: m6, shape: {box: [0.090, 0.679, 0.200]}, start: [-0.069, -0.287]}   # bar
