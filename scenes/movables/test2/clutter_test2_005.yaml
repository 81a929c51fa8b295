# clutter_test2_005: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000007: agent_radius=0.130 movables=11 room=3.463x3.201
# feasible by reference: reference: 2 blocker(s) parked; m1 to (-0.30, -1.07); m8 to (0.56, 1.04)
name: clutter_test2_005
bounds: [-1.732, -1.601, 1.732, 1.601]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.249, -0.832]
object: {name: target, shape: {box: [0.267, 0.267, 0.200]}, start: [-1.168, 0.115]}
goal: {center: [1.187, -0.545], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.141, 0.200]}, start: [-0.818, -0.313]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.306, 0.088, 0.200], pose: [-0.000, -0.109]}, {box: [0.088, 0.218, 0.200], pose: [0.109, 0.044]}]}, start: [0.024, 0.529]}   # ell
  - {name: m3, shape: {compound: [{box: [0.436, 0.114, 0.200], pose: [0.000, -0.161]}, {box: [0.114, 0.322, 0.200], pose: [-0.161, 0.057]}]}, start: [1.213, 0.731]}   # ell
  - {name: m4, shape: {compound: [{box: [0.357, 0.090, 0.200], pose: [0.000, -0.134]}, {box: [0.090, 0.267, 0.200], pose: [-0.134, 0.045]}]}, start: [0.427, -0.730]}   # ell
  - {name: m5, shape: {box: [0.090, 0.642, 0.200]}, start: [1.602, -1.251]}   # bar
  - {name: m6, shape: {box: [0.232, 0.355, 0.200]}, start: [-0.869, 0.747]}   # box
  - {name: m7, shape: {box: [0.089, 0.362, 0.200]}, start: [-1.597, 0.561]}   # bar
  - {name: m8, shape: {compound: [{box: [0.334, 0.102, 0.200], pose: [0.000, -0.116]}, {box: [0.102, 0.232, 0.200], pose: [-0.116, 0.051]}]}, start: [0.560, 0.163]}   # ell
  - {name: m9, shape: {box: [0.129, 0.678, 0.200]}, start: [1.660, 0.256]}   # bar
  - {name: m10, shape: {box: [0.191, 0.228, 0.200]}, start: [-0.937, -1.388]}   # box
  - {name: m11, shape: {box: [0.164, 0.222, 0.200]}, start: [-1.602, -0.987]}   # box
