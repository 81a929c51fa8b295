# clutter_test_020: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000026: agent_radius=0.220 movables=9 room=4.268x2.814
# feasible by reference: reference: 3 blocker(s) parked; m1 to (-0.51, 0.48); m7 to (-0.32, -0.51); m4 to (-1.23, -0.89)
name: clutter_test_020
bounds: [-2.134, -1.407, 2.134, 1.407]
robot: robots/disc_agent_r220.urdf
agent_start: [1.545, 0.609]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [1.703, -0.248]}
goal: {center: [-1.494, -0.612], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.127, 0.200]}, start: [-0.514, 0.402]}   # cylinder
  - {name: m2, shape: {cylinder: [0.194, 0.200]}, start: [-1.823, 0.286]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.426, 0.116, 0.200], pose: [-0.000, -0.155]}, {box: [0.116, 0.310, 0.200], pose: [0.155, 0.058]}]}, start: [-0.690, -0.707]}   # ell
  - {name: m4, shape: {compound: [{box: [0.461, 0.120, 0.200], pose: [0.000, 0.171]}, {box: [0.120, 0.341, 0.200], pose: [-0.171, -0.060]}]}, start: [-1.308, -0.687]}   # ell
  - {name: m5, shape: {box: [0.392, 0.354, 0.200]}, start: [-1.817, 0.959]}   # box
  - {name: m6, shape: {compound: [{box: [0.325, 0.106, 0.200], pose: [0.000, 0.110]}, {box: [0.106, 0.219, 0.200], pose: [-0.110, -0.053]}]}, start: [-1.677, -1.132]}   # ell
  - {name: m7, shape: {cylinder: [0.095, 0.200]}, start: [-0.442, -0.269]}   # cylinder
  - {name: m8, shape: {box: [0.373, 0.114, 0.200]}, start: [0.182, -1.093]}   # bar
  - {name: m9, shape: {cylinder: [0.094, 0.200]}, start: [-0.218, 1.178]}   # cylinder
