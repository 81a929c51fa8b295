# clutter_test_007: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000010: agent_radius=0.140 movables=11 room=3.021x2.715
# feasible by reference: reference: 2 blocker(s) parked; m3 to (-1.21, -0.38); m11 to (0.50, -0.49)
name: clutter_test_007
bounds: [-1.511, -1.358, 1.511, 1.358]
robot: robots/disc_agent_r140.urdf
agent_start: [1.031, 0.347]
object: {name: target, shape: {box: [0.328, 0.328, 0.200]}, start: [1.123, 0.816]}
goal: {center: [-0.807, 0.852], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.268, 0.195, 0.200]}, start: [-0.036, -0.856]}   # box
  - {name: m2, shape: {cylinder: [0.150, 0.200]}, start: [-1.067, -0.811]}   # cylinder
  - {name: m3, shape: {cylinder: [0.197, 0.200]}, start: [0.067, 0.618]}   # cylinder
  - {name: m4, shape: {box: [0.265, 0.206, 0.200]}, start: [-1.059, 0.424]}   # box
  - {name: m5, shape: {cylinder: [0.111, 0.200]}, start: [0.240, -0.170]}   # cylinder
  - {name: m6, shape: {compound: [{box: [0.394, 0.103, 0.200], pose: [0.000, 0.146]}, {box: [0.103, 0.291, 0.200], pose: [-0.146, -0.052]}]}, start: [0.970, -0.719]}   # ell
  - {name: m7, shape: {compound: [{box: [0.386, 0.095, 0.200], pose: [-0.000, 0.146]}, {box: [0.095, 0.291, 0.200], pose: [0.146, -0.048]}]}, start: [-1.219, 1.080]}   # ell
  - {name: m8, shape: {compound: [{box: [0.487, 0.094, 0.200], pose: [-0.000, -0.197]}, {box: [0.094, 0.393, 0.200], pose: [0.197, 0.047]}]}, start: [-0.185, -0.299]}   # ell
  - {name: m9, shape: {box: [0.299, 0.225, 0.200]}, start: [1.302, -0.115]}   # box
  - {name: m10, shape: {cylinder: [0.101, 0.200]}, start: [-0.671, -1.053]}   # cylinder
  - {name: m11, shape: {cylinder: [0.182, 0.200]}, start: [-0.065, 1.148]}   # cylinder
