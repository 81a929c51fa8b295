# clutter_test_003: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000006: agent_radius=0.160 movables=13 room=3.901x3.755
# feasible by reference: reference: 4 blocker(s) parked; m11 to (1.63, 1.47); m1 to (-0.26, -1.35); m8 to (-1.60, -1.29); m7 to (0.52, -0.28)
name: clutter_test_003
bounds: [-1.951, -1.878, 1.951, 1.878]
robot: robots/disc_agent_r160.urdf
agent_start: [1.278, -1.068]
object: {name: target, shape: {box: [0.162, 0.162, 0.200]}, start: [1.466, 0.231]}
goal: {center: [-1.178, 1.047], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.366, 0.191, 0.200]}, start: [0.625, 0.046]}   # box
  - {name: m2, shape: {compound: [{box: [0.424, 0.089, 0.200], pose: [0.000, 0.167]}, {box: [0.089, 0.335, 0.200], pose: [-0.167, -0.045]}]}, start: [0.728, 0.609]}   # ell
  - {name: m3, shape: {cylinder: [0.195, 0.200]}, start: [-0.644, -0.533]}   # cylinder
  - {name: m4, shape: {box: [0.511, 0.116, 0.200]}, start: [-1.121, -0.929]}   # bar
  - {name: m5, shape: {compound: [{box: [0.482, 0.097, 0.200], pose: [0.000, 0.193]}, {box: [0.097, 0.385, 0.200], pose: [-0.193, -0.049]}]}, start: [1.233, 1.152]}   # ell
  - {name: m6, shape: {box: [0.413, 0.085, 0.200]}, start: [1.154, -1.432]}   # bar
  - {name: m7, shape: {box: [0.710, 0.121, 0.200]}, start: [0.523, 0.244]}   # bar
  - {name: m8, shape: {box: [0.365, 0.232, 0.200]}, start: [-1.325, 0.707]}   # box
  - {name: m9, shape: {cylinder: [0.128, 0.200]}, start: [0.071, -1.749]}   # cylinder
  - {name: m10, shape: {cylinder: [0.172, 0.200]}, start: [0.212, -0.575]}   # cylinder
  - {name: m11, shape: {cylinder: [0.106, 0.200]}, start: [1.114, 0.113]}   # cylinder
  - {name: m12, shape: {cylinder: [0.086, 0.200]}, start: [-1.723, 0.088]}   # cylinder
  - {name: m13, shape: {box: [0.351, 0.305, 0.200]}, start: [0.705, 1.644]}   # box
