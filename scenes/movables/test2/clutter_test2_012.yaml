# clutter_test2_012: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000019: agent_radius=0.150 movables=9 room=4.121x2.946
# feasible by reference: reference: 4 blocker(s) parked; m9 to (-0.21, 1.24); m5 to (0.74, -1.12); m7 to (-0.11, 0.48); m4 to (-0.54, 1.18)
name: clutter_test2_012
bounds: [-2.061, -1.473, 2.061, 1.473]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.193, 0.294]
object: {name: target, shape: {cylinder: [0.153, 0.200]}, start: [-1.574, -0.576]}
goal: {center: [1.045, 0.695], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.444, 0.088, 0.200], pose: [0.000, 0.178]}, {box: [0.088, 0.356, 0.200], pose: [-0.178, -0.044]}]}, start: [-0.500, -1.190]}   # ell
  - {name: m2, shape: {box: [0.246, 0.313, 0.200]}, start: [1.753, -0.018]}   # box
  - {name: m3, shape: {cylinder: [0.136, 0.200]}, start: [1.561, 1.044]}   # cylinder
  - {name: m4, shape: {cylinder: [0.199, 0.200]}, start: [0.816, 0.904]}   # cylinder
  - {name: m5, shape: {box: [0.136, 0.687, 0.200]}, start: [0.738, -0.521]}   # bar
  - {name: m6, shape: {box: [0.331, 0.357, 0.200]}, start: [-0.956, -0.992]}   # box
  - {name: m7, shape: {compound: [{box: [0.349, 0.089, 0.200], pose: [0.000, 0.130]}, {box: [0.089, 0.260, 0.200], pose: [-0.130, -0.045]}]}, start: [0.975, 0.325]}   # ell
  - {name: m8, shape: {compound: [{box: [0.382, 0.110, 0.200], pose: [-0.000, -0.136]}, {box: [0.110, 0.272, 0.200], pose: [0.136, 0.055]}]}, start: [0.366, 0.660]}   # ell
  - {name: m9, shape: {box: [0.166, 0.352, 0.200]}, start: [0.232, -0.598]}   # box
