# clutter_test_031: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000043: agent_radius=0.240 movables=14 room=3.990x3.763
# feasible by reference: reference: 6 blocker(s) parked; m5 to (-0.23, -1.11); m10 to (-1.02, -0.68); m13 to (-1.06, -0.89); m1 to (-0.35, -1.42); m9 to (-0.25, 0.21); m12 to (-0.71, 1.35)
name: clutter_test_031
bounds: [-1.995, -1.882, 1.995, 1.882]
robot: robots/disc_agent_r240.urdf
agent_start: [1.539, -1.175]
object: {name: target, shape: {cylinder: [0.097, 0.200]}, start: [1.246, 1.013]}
goal: {center: [-1.582, -0.531], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.105, 0.336, 0.200]}, start: [-1.311, -0.135]}   # bar
  - {name: m2, shape: {box: [0.634, 0.147, 0.200]}, start: [0.323, -1.276]}   # bar
  - {name: m3, shape: {box: [0.174, 0.268, 0.200]}, start: [-1.757, 1.638]}   # box
  - {name: m4, shape: {box: [0.169, 0.198, 0.200]}, start: [0.094, -0.140]}   # box
  - {name: m5, shape: {cylinder: [0.123, 0.200]}, start: [1.213, 0.013]}   # cylinder
  - {name: m6, shape: {compound: [{box: [0.326, 0.094, 0.200], pose: [-0.000, 0.116]}, {box: [0.094, 0.232, 0.200], pose: [0.116, -0.047]}]}, start: [1.149, -1.620]}   # ell
  - {name: m7, shape: {box: [0.105, 0.730, 0.200]}, start: [-0.612, -0.615]}   # bar
  - {name: m8, shape: {box: [0.254, 0.158, 0.200]}, start: [0.445, 1.450]}   # box
  - {name: m9, shape: {cylinder: [0.156, 0.200]}, start: [-0.253, 0.255]}   # cylinder
  - {name: m10, shape: {box: [0.358, 0.093, 0.200]}, start: [-1.135, -0.682]}   # bar
  - {name: m11, shape: {box: [0.379, 0.093, 0.200]}, start: [0.571, -0.232]}   # bar
  - {name: m12, shape: {box: [0.194, 0.398, 0.200]}, start: [-0.469, 1.032]}   # box
  - {name: m13, shape: {box: [0.268, 0.248, 0.200]}, start: [-1.536, -0.894]}   # box
  - {name: m14, shape: {cylinder: [0.124, 0.200]}, start: [-0.452, 1.479]}   # cylinder
