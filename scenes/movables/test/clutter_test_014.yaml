# clutter_test_014: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000018: agent_radius=0.230 movables=6 room=4.160x3.437
# feasible by reference: reference: 3 blocker(s) parked; m3 to (0.15, -1.06); m4 to (-0.73, -1.07); m6 to (0.65, -0.73)
name: clutter_test_014
bounds: [-2.080, -1.719, 2.080, 1.719]
robot: robots/disc_agent_r230.urdf
agent_start: [1.354, 0.912]
object: {name: target, shape: {cylinder: [0.145, 0.200]}, start: [1.324, 0.371]}
goal: {center: [-1.444, 0.246], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.418, 0.092, 0.200], pose: [-0.000, 0.163]}, {box: [0.092, 0.326, 0.200], pose: [0.163, -0.046]}]}, start: [-1.480, -1.063]}   # ell
  - {name: m2, shape: {box: [0.243, 0.392, 0.200]}, start: [1.716, -0.520]}   # box
  - {name: m3, shape: {compound: [{box: [0.499, 0.093, 0.200], pose: [0.000, 0.203]}, {box: [0.093, 0.406, 0.200], pose: [-0.203, -0.047]}]}, start: [-0.093, 0.779]}   # ell
  - {name: m4, shape: {box: [0.144, 0.520, 0.200]}, start: [-0.209, 0.132]}   # bar
  - {name: m5, shape: {box: [0.505, 0.113, 0.200]}, start: [0.294, 1.227]}   # bar
  - {name: m6, shape: {cylinder: [0.150, 0.200]}, start: [-1.107, 0.186]}   # cylinder
