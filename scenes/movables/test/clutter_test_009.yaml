# clutter_test_009: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000012: agent_radius=0.240 movables=13 room=3.761x3.365
# feasible by reference: reference: 5 blocker(s) parked; m3 to (-0.10, -0.32); m8 to (-0.42, -0.61); m9 to (-0.72, -0.90); m5 to (-1.00, -0.90); m4 to (1.09, 1.56)
name: clutter_test_009
bounds: [-1.881, -1.683, 1.881, 1.683]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.293, 0.300]
object: {name: target, shape: {box: [0.175, 0.175, 0.200]}, start: [-1.440, 1.313]}
goal: {center: [1.471, 0.173], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.339, 0.180, 0.200]}, start: [0.937, -0.776]}   # box
  - {name: m2, shape: {box: [0.348, 0.104, 0.200]}, start: [1.348, -0.772]}   # bar
  - {name: m3, shape: {compound: [{box: [0.333, 0.091, 0.200], pose: [0.000, -0.121]}, {box: [0.091, 0.242, 0.200], pose: [-0.121, 0.046]}]}, start: [-1.379, 0.756]}   # ell
  - {name: m4, shape: {box: [0.322, 0.194, 0.200]}, start: [1.086, 1.519]}   # box
  - {name: m5, shape: {box: [0.209, 0.215, 0.200]}, start: [0.563, 1.063]}   # box
  - {name: m6, shape: {box: [0.119, 0.388, 0.200]}, start: [1.205, -1.163]}   # bar
  - {name: m7, shape: {box: [0.242, 0.248, 0.200]}, start: [-1.226, -1.410]}   # box
  - {name: m8, shape: {cylinder: [0.137, 0.200]}, start: [-0.056, 0.667]}   # cylinder
  - {name: m9, shape: {box: [0.240, 0.368, 0.200]}, start: [1.003, -0.100]}   # box
  - {name: m10, shape: {cylinder: [0.168, 0.200]}, start: [1.656, -1.246]}   # cylinder
  - {name: m11, shape: {box: [0.119, 0.309, 0.200]}, start: [0.865, -1.237]}   # bar
  - {name: m12, shape: {box: [0.098, 0.740, 0.200]}, start: [0.649, -0.773]}   # bar
  - {name: m13, shape: {cylinder: [0.090, 0.200]}, start: [-0.281, -1.543]}   # cylinder
