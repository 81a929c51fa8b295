# clutter_test_008: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000011: agent_radius=0.120 movables=13 room=4.865x2.518
# feasible by reference: reference: 4 blocker(s) parked; m8 to (-2.02, -1.08); m4 to (-2.31, 0.73); m5 to (0.47, 0.86); m13 to (1.34, -0.98)
name: clutter_test_008
bounds: [-2.433, -1.259, 2.433, 1.259]
robot: robots/disc_agent_r120.urdf
agent_start: [2.125, 0.472]
object: {name: target, shape: {box: [0.308, 0.308, 0.200]}, start: [1.808, -0.041]}
goal: {center: [-1.257, -0.036], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.327, 0.103, 0.200], pose: [0.000, 0.112]}, {box: [0.103, 0.224, 0.200], pose: [-0.112, -0.052]}]}, start: [-0.016, -0.769]}   # ell
  - {name: m2, shape: {box: [0.785, 0.127, 0.200]}, start: [-0.542, 0.419]}   # bar
  - {name: m3, shape: {box: [0.341, 0.287, 0.200]}, start: [-1.941, 0.969]}   # box
  - {name: m4, shape: {box: [0.134, 0.705, 0.200]}, start: [-0.789, -0.387]}   # bar
  - {name: m5, shape: {cylinder: [0.122, 0.200]}, start: [0.471, 0.144]}   # cylinder
  - {name: m6, shape: {compound: [{box: [0.446, 0.084, 0.200], pose: [0.000, -0.181]}, {box: [0.084, 0.362, 0.200], pose: [-0.181, 0.042]}]}, start: [1.064, 0.513]}   # ell
  - {name: m7, shape: {box: [0.760, 0.085, 0.200]}, start: [0.306, -1.165]}   # bar
  - {name: m8, shape: {cylinder: [0.158, 0.200]}, start: [-1.136, 0.124]}   # cylinder
  - {name: m9, shape: {cylinder: [0.183, 0.200]}, start: [-2.079, -0.643]}   # cylinder
  - {name: m10, shape: {cylinder: [0.082, 0.200]}, start: [2.163, -0.508]}   # cylinder
  - {name: m11, shape: {compound: [{box: [0.360, 0.094, 0.200], pose: [-0.000, 0.133]}, {box: [0.094, 0.266, 0.200], pose: [0.133, -0.047]}]}, start: [1.609, -0.607]}   # ell
  - {name: m12, shape: {box: [0.304, 0.296, 0.200]}, start: [-0.358, 0.960]}   # box
  - {name: m13, shape: {box: [0.085, 0.335, 0.200]}, start: [1.464, 0.065]}   # bar
