# clutter_dev_010: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 12: agent_radius=0.110 movables=6 room=3.055x2.695
# feasible by reference: reference: 2 blocker(s) parked; m6 to (0.83, 0.90); m1 to (-0.48, -0.69)
name: clutter_dev_010
bounds: [-1.528, -1.348, 1.528, 1.348]
robot: robots/disc_agent_r110.urdf
agent_start: [1.210, 0.976]
object: {name: target, shape: {box: [0.257, 0.257, 0.200]}, start: [0.974, -0.161]}
goal: {center: [-0.848, -0.148], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.108, 0.720, 0.200]}, start: [-0.481, -0.253]}   # bar
  - {name: m2, shape: {box: [0.110, 0.646, 0.200]}, start: [-1.252, 0.567]}   # bar
  - {name: m3, shape: {cylinder: [0.164, 0.200]}, start: [0.337, -1.101]}   # cylinder
  - {name: m4, shape: {compound: [{box: [0.476, 0.101, 0.200], pose: [0.000, 0.188]}, {box: [0.101, 0.375, 0.200], pose: [-0.188, -0.051]}]}, start: [-1.271, -0.334]}   # ell
  - {name: m5, shape: {box: [0.091, 0.308, 0.200]}, start: [-0.641, -1.134]}   # bar
  - {name: m6, shape: {box: [0.087, 0.704, 0.200]}, start: [0.867, 0.904]}   # bar
