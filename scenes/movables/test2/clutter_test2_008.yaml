# clutter_test2_008: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000014: agent_radius=0.190 movables=10 room=3.382x3.536
# feasible by reference: reference: 5 blocker(s) parked; m9 to (0.51, -1.12); m2 to (0.22, -0.91); m7 to (0.14, -0.05); m8 to (0.64, 0.77); m4 to (-1.33, 0.88)
name: clutter_test2_008
bounds: [-1.691, -1.768, 1.691, 1.768]
robot: robots/disc_agent_r190.urdf
agent_start: [1.298, -0.101]
object: {name: target, shape: {cylinder: [0.135, 0.200]}, start: [1.219, 1.443]}
goal: {center: [-1.070, -0.799], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.319, 0.114, 0.200], pose: [-0.000, 0.103]}, {box: [0.114, 0.205, 0.200], pose: [0.103, -0.057]}]}, start: [-0.366, -1.295]}   # ell
  - {name: m2, shape: {box: [0.329, 0.307, 0.200]}, start: [-0.856, -1.111]}   # box
  - {name: m3, shape: {compound: [{box: [0.437, 0.081, 0.200], pose: [-0.000, 0.178]}, {box: [0.081, 0.356, 0.200], pose: [0.178, -0.041]}]}, start: [1.243, -0.825]}   # ell
  - {name: m4, shape: {cylinder: [0.159, 0.200]}, start: [-0.890, 0.879]}   # cylinder
  - {name: m5, shape: {compound: [{box: [0.409, 0.114, 0.200], pose: [-0.000, -0.148]}, {box: [0.114, 0.295, 0.200], pose: [0.148, 0.057]}]}, start: [0.213, 0.440]}   # ell
  - {name: m6, shape: {box: [0.109, 0.711, 0.200]}, start: [0.843, -0.841]}   # bar
  - {name: m7, shape: {box: [0.169, 0.344, 0.200]}, start: [-0.382, 1.225]}   # box
  - {name: m8, shape: {box: [0.386, 0.261, 0.200]}, start: [0.642, 0.845]}   # box
  - {name: m9, shape: {compound: [{box: [0.389, 0.087, 0.200], pose: [-0.000, -0.151]}, {box: [0.087, 0.302, 0.200], pose: [0.151, 0.044]}]}, start: [1.071, 1.041]}   # ell
  - {name: m10, shape: {box: [0.293, 0.293, 0.200]}, start: [-0.143, -0.482]}   # box
