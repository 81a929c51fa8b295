# clutter_test_033: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000045: agent_radius=0.180 movables=11 room=3.246x2.914
# feasible by reference: reference: 5 blocker(s) parked; m5 to (1.31, -1.23); m8 to (1.01, -1.25); m1 to (0.60, 0.84); m11 to (-1.36, 0.33); m3 to (-0.54, -0.29)
name: clutter_test_033
bounds: [-1.623, -1.457, 1.623, 1.457]
robot: robots/disc_agent_r180.urdf
agent_start: [1.302, -0.002]
object: {name: target, shape: {box: [0.191, 0.191, 0.200]}, start: [1.037, 0.461]}
goal: {center: [-1.107, -0.083], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.462, 0.084, 0.200], pose: [-0.000, 0.189]}, {box: [0.084, 0.378, 0.200], pose: [0.189, -0.042]}]}, start: [0.596, 0.795]}   # ell
  - {name: m2, shape: {box: [0.342, 0.157, 0.200]}, start: [0.118, -1.004]}   # box
  - {name: m3, shape: {compound: [{box: [0.471, 0.085, 0.200], pose: [-0.000, 0.193]}, {box: [0.085, 0.386, 0.200], pose: [0.193, -0.043]}]}, start: [-0.781, -0.248]}   # ell
  - {name: m4, shape: {compound: [{box: [0.398, 0.095, 0.200], pose: [-0.000, -0.152]}, {box: [0.095, 0.303, 0.200], pose: [0.152, 0.048]}]}, start: [-0.366, -0.903]}   # ell
  - {name: m5, shape: {box: [0.222, 0.348, 0.200]}, start: [0.547, 0.209]}   # box
  - {name: m6, shape: {box: [0.267, 0.302, 0.200]}, start: [0.630, -0.754]}   # box
  - {name: m7, shape: {box: [0.238, 0.335, 0.200]}, start: [-1.134, 0.808]}   # box
  - {name: m8, shape: {box: [0.197, 0.345, 0.200]}, start: [-0.115, 0.431]}   # box
  - {name: m9, shape: {box: [0.119, 0.706, 0.200]}, start: [-1.437, -0.767]}   # bar
  - {name: m10, shape: {cylinder: [0.160, 0.200]}, start: [-1.041, -0.695]}   # cylinder
  - {name: m11, shape: {cylinder: [0.166, 0.200]}, start: [-0.881, 0.325]}   # cylinder
