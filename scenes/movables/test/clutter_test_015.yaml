# clutter_test_015: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000019: agent_radius=0.140 movables=5 room=4.819x3.147
# feasible by reference: reference: 0 blocker(s) parked
name: clutter_test_015
bounds: [-2.410, -1.574, 2.410, 1.574]
robot: robots/disc_agent_r140.urdf
agent_start: [1.326, -0.276]
object: {name: target, shape: {box: [0.293, 0.293, 0.200]}, start: [1.717, -0.789]}
goal: {center: [-1.842, 0.440], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.088, 0.200]}, start: [-2.113, -1.221]}   # cylinder
  - {name: m2, shape: {cylinder: [0.190, 0.200]}, start: [-1.618, 0.819]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.363, 0.085, 0.200], pose: [0.000, 0.139]}, {box: [0.085, 0.278, 0.200], pose: [-0.139, -0.043]}]}, start: [-0.567, -0.167]}   # ell
  - {name: m4, shape: {cylinder: [0.109, 0.200]}, start: [1.634, -0.089]}   # cylinder
  - {name: m5, shape: {compound: [{box: [0.375, 0.117, 0.200], pose: [0.000, 0.129]}, {box: [0.117, 0.258, 0.200], pose: [-0.129, -0.059]}]}, start: [1.947, -1.213]}   # ell
