# clutter_test_016: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000021: agent_radius=0.170 movables=15 room=4.929x3.863
# feasible by reference: reference: 2 blocker(s) parked; m6 to (0.35, -0.77); m12 to (-0.34, -0.54)
name: clutter_test_016
bounds: [-2.465, -1.932, 2.465, 1.932]
robot: robots/disc_agent_r170.urdf
agent_start: [2.028, -0.355]
object: {name: target, shape: {cylinder: [0.111, 0.200]}, start: [1.867, 0.823]}
goal: {center: [-1.619, 0.793], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.115, 0.200]}, start: [-1.555, 1.699]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.333, 0.092, 0.200], pose: [-0.000, 0.121]}, {box: [0.092, 0.241, 0.200], pose: [0.121, -0.046]}]}, start: [1.590, 1.158]}   # ell
  - {name: m3, shape: {box: [0.249, 0.167, 0.200]}, start: [0.399, 1.279]}   # box
  - {name: m4, shape: {box: [0.550, 0.100, 0.200]}, start: [-0.730, 0.022]}   # bar
  - {name: m5, shape: {box: [0.353, 0.210, 0.200]}, start: [-2.157, 1.549]}   # box
  - {name: m6, shape: {box: [0.695, 0.104, 0.200]}, start: [2.029, 0.274]}   # bar
  - {name: m7, shape: {compound: [{box: [0.374, 0.113, 0.200], pose: [0.000, -0.131]}, {box: [0.113, 0.261, 0.200], pose: [-0.131, 0.057]}]}, start: [1.577, -0.867]}   # ell
  - {name: m8, shape: {compound: [{box: [0.357, 0.117, 0.200], pose: [0.000, -0.120]}, {box: [0.117, 0.240, 0.200], pose: [-0.120, 0.059]}]}, start: [1.228, 1.594]}   # ell
  - {name: m9, shape: {box: [0.084, 0.648, 0.200]}, start: [-1.303, -1.470]}   # bar
  - {name: m10, shape: {box: [0.563, 0.108, 0.200]}, start: [-0.345, -1.275]}   # bar
  - {name: m11, shape: {box: [0.133, 0.453, 0.200]}, start: [0.636, -0.173]}   # bar
  - {name: m12, shape: {box: [0.086, 0.345, 0.200]}, start: [0.216, 0.262]}   # bar
  - {name: m13, shape: {compound: [{box: [0.401, 0.118, 0.200], pose: [-0.000, 0.142]}, {box: [0.118, 0.283, 0.200], pose: [0.142, -0.059]}]}, start: [-1.641, -1.642]}   # ell
  - {name: m14, shape: {box: [0.205, 0.273, 0.200]}, start: [-0.536, -1.660]}   # box
  - {name: m15, shape: {box: [0.633, 0.145, 0.200]}, start: [1.168, -0.071]}   # bar
