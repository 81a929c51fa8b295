# clutter_test_034: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000047: agent_radius=0.230 movables=14 room=4.656x3.412
# feasible by reference: reference: 3 blocker(s) parked; m7 to (-2.24, 1.30); m10 to (-1.55, 1.34); m8 to (0.78, -0.56)
name: clutter_test_034
bounds: [-2.328, -1.706, 2.328, 1.706]
robot: robots/disc_agent_r230.urdf
agent_start: [1.680, 1.332]
object: {name: target, shape: {cylinder: [0.078, 0.200]}, start: [1.394, -1.227]}
goal: {center: [-1.517, -0.547], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.295, 0.262, 0.200]}, start: [1.021, 0.327]}   # box
  - {name: m2, shape: {compound: [{box: [0.307, 0.093, 0.200], pose: [-0.000, 0.107]}, {box: [0.093, 0.214, 0.200], pose: [0.107, -0.047]}]}, start: [0.814, 1.521]}   # ell
  - {name: m3, shape: {compound: [{box: [0.344, 0.102, 0.200], pose: [-0.000, 0.121]}, {box: [0.102, 0.242, 0.200], pose: [0.121, -0.051]}]}, start: [-1.070, 0.971]}   # ell
  - {name: m4, shape: {compound: [{box: [0.365, 0.100, 0.200], pose: [-0.000, -0.133]}, {box: [0.100, 0.265, 0.200], pose: [0.133, 0.050]}]}, start: [2.007, 0.259]}   # ell
  - {name: m5, shape: {cylinder: [0.130, 0.200]}, start: [0.769, -1.515]}   # cylinder
  - {name: m6, shape: {cylinder: [0.174, 0.200]}, start: [-0.435, 0.294]}   # cylinder
  - {name: m7, shape: {box: [0.113, 0.756, 0.200]}, start: [-0.158, -0.543]}   # bar
  - {name: m8, shape: {box: [0.746, 0.123, 0.200]}, start: [1.503, -0.962]}   # bar
  - {name: m9, shape: {cylinder: [0.192, 0.200]}, start: [0.504, 0.278]}   # cylinder
  - {name: m10, shape: {compound: [{box: [0.494, 0.103, 0.200], pose: [0.000, 0.196]}, {box: [0.103, 0.391, 0.200], pose: [-0.196, -0.052]}]}, start: [-1.429, -0.856]}   # ell
  - {name: m11, shape: {box: [0.143, 0.397, 0.200]}, start: [0.102, -0.008]}   # bar
  - {name: m12, shape: {box: [0.272, 0.340, 0.200]}, start: [0.023, 1.208]}   # box
  - {name: m13, shape: {cylinder: [0.125, 0.200]}, start: [0.233, 0.717]}   # cylinder
  - {name: m14, shape: {compound: [{box: [0.426, 0.119, 0.200], pose: [0.000, -0.154]}, {box: [0.119, 0.307, 0.200], pose: [-0.154, 0.060]}]}, start: [-0.493, 1.366]}   # ell
