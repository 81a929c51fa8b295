# clutter_test_002: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000005: agent_radius=0.160 movables=8 room=3.773x3.230
# feasible by reference: reference: 2 blocker(s) parked; m4 to (-0.44, -1.40); m7 to (0.17, 0.74)
name: clutter_test_002
bounds: [-1.887, -1.615, 1.887, 1.615]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.468, -0.849]
object: {name: target, shape: {box: [0.276, 0.276, 0.200]}, start: [-1.040, -0.371]}
goal: {center: [1.181, -0.964], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.134, 0.200]}, start: [-0.286, 0.873]}   # cylinder
  - {name: m2, shape: {box: [0.373, 0.245, 0.200]}, start: [-1.016, 0.469]}   # box
  - {name: m3, shape: {box: [0.213, 0.189, 0.200]}, start: [1.709, -0.995]}   # box
  - {name: m4, shape: {box: [0.247, 0.251, 0.200]}, start: [-1.163, -1.123]}   # box
  - {name: m5, shape: {cylinder: [0.132, 0.200]}, start: [1.100, 1.097]}   # cylinder
  - {name: m6, shape: {cylinder: [0.106, 0.200]}, start: [0.513, 0.878]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.399, 0.109, 0.200], pose: [-0.000, 0.145]}, {box: [0.109, 0.290, 0.200], pose: [0.145, -0.055]}]}, start: [0.174, -0.625]}   # ell
  - {name: m8, shape: {compound: [{box: [0.355, 0.109, 0.200], pose: [0.000, 0.123]}, {box: [0.109, 0.246, 0.200], pose: [-0.123, -0.055]}]}, start: [1.050, 0.288]}   # ell
