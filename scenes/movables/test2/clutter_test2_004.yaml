# clutter_test2_004: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000006: agent_radius=0.120 movables=8 room=3.853x3.877
# feasible by reference: reference: 4 blocker(s) parked; m5 to (-0.80, 1.46); m1 to (-0.38, -1.30); m4 to (1.07, -1.29); m3 to (0.04, 1.05)
name: clutter_test2_004
bounds: [-1.927, -1.939, 1.927, 1.939]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.560, 0.216]
object: {name: target, shape: {box: [0.280, 0.280, 0.200]}, start: [-1.386, -0.277]}
goal: {center: [1.191, 1.307], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.302, 0.364, 0.200]}, start: [-0.376, -0.142]}   # box
  - {name: m2, shape: {box: [0.142, 0.493, 0.200]}, start: [-0.870, -1.568]}   # bar
  - {name: m3, shape: {compound: [{box: [0.431, 0.104, 0.200], pose: [-0.000, 0.164]}, {box: [0.104, 0.327, 0.200], pose: [0.164, -0.052]}]}, start: [1.401, 0.688]}   # ell
  - {name: m4, shape: {cylinder: [0.158, 0.200]}, start: [1.075, -0.254]}   # cylinder
  - {name: m5, shape: {box: [0.082, 0.668, 0.200]}, start: [-0.841, 0.135]}   # bar
  - {name: m6, shape: {cylinder: [0.157, 0.200]}, start: [-1.168, -1.203]}   # cylinder
  - {name: m7, shape: {box: [0.298, 0.387, 0.200]}, start: [-0.263, 0.813]}   # box
  - {name: m8, shape: {compound: [{box: [0.304, 0.094, 0.200], pose: [-0.000, -0.105]}, {box: [0.094, 0.210, 0.200], pose: [0.105, 0.047]}]}, start: [0.391, -0.971]}   # ell
