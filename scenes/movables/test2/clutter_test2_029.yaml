# clutter_test2_029: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000038: agent_radius=0.220 movables=10 room=4.197x2.840
# feasible by reference: reference: 1 blocker(s) parked; m8 to (0.13, 0.81)
name: clutter_test2_029
bounds: [-2.099, -1.420, 2.099, 1.420]
robot: robots/disc_agent_r220.urdf
agent_start: [1.233, -0.937]
object: {name: target, shape: {box: [0.350, 0.350, 0.200]}, start: [1.622, -0.225]}
goal: {center: [-1.051, -0.261], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.096, 0.200]}, start: [-1.108, 0.089]}   # cylinder
  - {name: m2, shape: {box: [0.253, 0.189, 0.200]}, start: [1.297, 0.697]}   # box
  - {name: m3, shape: {cylinder: [0.092, 0.200]}, start: [-1.017, 0.752]}   # cylinder
  - {name: m4, shape: {compound: [{box: [0.346, 0.120, 0.200], pose: [0.000, -0.113]}, {box: [0.120, 0.226, 0.200], pose: [-0.113, 0.060]}]}, start: [0.554, 0.649]}   # ell
  - {name: m5, shape: {box: [0.319, 0.128, 0.200]}, start: [-0.305, 0.106]}   # bar
  - {name: m6, shape: {box: [0.269, 0.250, 0.200]}, start: [1.176, 0.257]}   # box
  - {name: m7, shape: {cylinder: [0.126, 0.200]}, start: [1.818, 0.745]}   # cylinder
  - {name: m8, shape: {cylinder: [0.129, 0.200]}, start: [0.254, -0.307]}   # cylinder
  - {name: m9, shape: {cylinder: [0.181, 0.200]}, start: [-0.517, -1.215]}   # cylinder
  - {name: m10, shape: {compound: [{box: [0.443, 0.091, 0.200], pose: [0.000, -0.176]}, {box: [0.091, 0.352, 0.200], pose: [-0.176, 0.046]}]}, start: [-0.663, 0.754]}   # ell
