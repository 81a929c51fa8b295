# clutter_test2_031: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000040: agent_radius=0.180 movables=6 room=3.085x3.302
# feasible by reference: reference: 1 blocker(s) parked; m1 to (0.52, 1.35)
name: clutter_test2_031
bounds: [-1.543, -1.651, 1.543, 1.651]
robot: robots/disc_agent_r180.urdf
agent_start: [1.132, -0.612]
object: {name: target, shape: {cylinder: [0.096, 0.200]}, start: [0.983, 0.361]}
goal: {center: [-0.844, 0.330], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.167, 0.200]}, start: [0.522, 0.390]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.432, 0.093, 0.200], pose: [0.000, 0.169]}, {box: [0.093, 0.339, 0.200], pose: [-0.169, -0.047]}]}, start: [-0.753, 1.088]}   # ell
  - {name: m3, shape: {compound: [{box: [0.350, 0.099, 0.200], pose: [-0.000, 0.126]}, {box: [0.099, 0.251, 0.200], pose: [0.126, -0.050]}]}, start: [1.189, 1.147]}   # ell
  - {name: m4, shape: {box: [0.116, 0.761, 0.200]}, start: [-0.163, 0.865]}   # bar
  - {name: m5, shape: {box: [0.139, 0.779, 0.200]}, start: [-0.502, -1.119]}   # bar
  - {name: m6, shape: {box: [0.211, 0.152, 0.200]}, start: [1.278, -1.311]}   # box
