# clutter_test_010: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000013: agent_radius=0.120 movables=14 room=3.588x3.112
# feasible by reference: reference: 5 blocker(s) parked; m9 to (0.16, 1.06); m7 to (0.12, 0.90); m14 to (-0.17, 1.20); m6 to (0.35, -1.28); m1 to (-0.08, 0.68)
name: clutter_test_010
bounds: [-1.794, -1.556, 1.794, 1.556]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.099, 0.595]
object: {name: target, shape: {cylinder: [0.095, 0.200]}, start: [-1.504, -0.300]}
goal: {center: [1.277, 0.444], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.385, 0.096, 0.200], pose: [0.000, -0.145]}, {box: [0.096, 0.289, 0.200], pose: [-0.145, 0.048]}]}, start: [1.396, -0.475]}   # ell
  - {name: m2, shape: {box: [0.096, 0.611, 0.200]}, start: [-1.346, -0.948]}   # bar
  - {name: m3, shape: {cylinder: [0.198, 0.200]}, start: [-0.111, -1.205]}   # cylinder
  - {name: m4, shape: {box: [0.118, 0.620, 0.200]}, start: [-0.536, 0.165]}   # bar
  - {name: m5, shape: {compound: [{box: [0.485, 0.118, 0.200], pose: [-0.000, 0.184]}, {box: [0.118, 0.367, 0.200], pose: [0.184, -0.059]}]}, start: [1.525, -1.178]}   # ell
  - {name: m6, shape: {box: [0.163, 0.362, 0.200]}, start: [0.355, -0.524]}   # box
  - {name: m7, shape: {box: [0.550, 0.130, 0.200]}, start: [0.840, 0.139]}   # bar
  - {name: m8, shape: {compound: [{box: [0.405, 0.090, 0.200], pose: [0.000, -0.158]}, {box: [0.090, 0.315, 0.200], pose: [-0.158, 0.045]}]}, start: [0.969, -1.002]}   # ell
  - {name: m9, shape: {box: [0.618, 0.084, 0.200]}, start: [-1.284, 0.255]}   # bar
  - {name: m10, shape: {compound: [{box: [0.398, 0.109, 0.200], pose: [-0.000, 0.145]}, {box: [0.109, 0.289, 0.200], pose: [0.145, -0.055]}]}, start: [-1.200, 1.336]}   # ell
  - {name: m11, shape: {cylinder: [0.151, 0.200]}, start: [-0.634, -0.673]}   # cylinder
  - {name: m12, shape: {box: [0.182, 0.316, 0.200]}, start: [1.085, 1.180]}   # box
  - {name: m13, shape: {cylinder: [0.159, 0.200]}, start: [0.677, 0.409]}   # cylinder
  - {name: m14, shape: {box: [0.468, 0.145, 0.200]}, start: [-1.089, -0.242]}   # bar
