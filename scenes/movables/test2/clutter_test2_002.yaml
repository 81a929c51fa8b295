# clutter_test2_002: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000002: agent_radius=0.140 movables=16 room=3.727x3.737
# feasible by reference: reference: 5 blocker(s) parked; m13 to (-0.98, 0.59); m16 to (1.37, 0.88); m1 to (-0.49, -0.74); m4 to (-0.92, -0.63); m11 to (0.19, 0.35)
name: clutter_test2_002
bounds: [-1.864, -1.869, 1.864, 1.869]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.447, 1.276]
object: {name: target, shape: {cylinder: [0.157, 0.200]}, start: [-1.441, -1.466]}
goal: {center: [1.071, 1.052], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.461, 0.103, 0.200], pose: [-0.000, 0.179]}, {box: [0.103, 0.358, 0.200], pose: [0.179, -0.052]}]}, start: [-0.492, -0.819]}   # ell
  - {name: m2, shape: {compound: [{box: [0.479, 0.091, 0.200], pose: [0.000, -0.194]}, {box: [0.091, 0.388, 0.200], pose: [-0.194, 0.046]}]}, start: [1.474, -1.392]}   # ell
  - {name: m3, shape: {cylinder: [0.086, 0.200]}, start: [0.843, -1.767]}   # cylinder
  - {name: m4, shape: {box: [0.125, 0.704, 0.200]}, start: [-0.920, -0.991]}   # bar
  - {name: m5, shape: {cylinder: [0.122, 0.200]}, start: [0.638, -0.794]}   # cylinder
  - {name: m6, shape: {box: [0.233, 0.369, 0.200]}, start: [0.102, -0.540]}   # box
  - {name: m7, shape: {cylinder: [0.096, 0.200]}, start: [1.717, 1.576]}   # cylinder
  - {name: m8, shape: {box: [0.255, 0.169, 0.200]}, start: [1.620, 0.236]}   # box
  - {name: m9, shape: {cylinder: [0.083, 0.200]}, start: [-0.868, 0.191]}   # cylinder
  - {name: m10, shape: {cylinder: [0.116, 0.200]}, start: [1.289, -0.612]}   # cylinder
  - {name: m11, shape: {box: [0.182, 0.194, 0.200]}, start: [-0.615, -1.487]}   # box
  - {name: m12, shape: {box: [0.189, 0.347, 0.200]}, start: [-1.180, 1.495]}   # box
  - {name: m13, shape: {box: [0.539, 0.110, 0.200]}, start: [-1.463, 0.590]}   # bar
  - {name: m14, shape: {box: [0.148, 0.457, 0.200]}, start: [0.228, -0.020]}   # bar
  - {name: m15, shape: {box: [0.204, 0.334, 0.200]}, start: [1.311, 0.135]}   # box
  - {name: m16, shape: {compound: [{box: [0.400, 0.110, 0.200], pose: [0.000, -0.145]}, {box: [0.110, 0.290, 0.200], pose: [-0.145, 0.055]}]}, start: [1.008, 0.878]}   # ell
