# clutter_test_038: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000051: agent_radius=0.160 movables=10 room=3.694x3.827
# feasible by reference: reference: 2 blocker(s) parked; m3 to (-0.47, -0.02); m6 to (0.74, -0.47)
name: clutter_test_038
bounds: [-1.847, -1.914, 1.847, 1.914]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.077, 1.430]
object: {name: target, shape: {cylinder: [0.116, 0.200]}, start: [-1.315, 1.018]}
goal: {center: [0.988, 0.365], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.100, 0.308, 0.200]}, start: [0.978, -0.024]}   # bar
  - {name: m2, shape: {cylinder: [0.118, 0.200]}, start: [-1.468, -0.305]}   # cylinder
  - {name: m3, shape: {box: [0.203, 0.366, 0.200]}, start: [-0.553, 1.383]}   # box
  - {name: m4, shape: {compound: [{box: [0.343, 0.106, 0.200], pose: [0.000, -0.119]}, {box: [0.106, 0.237, 0.200], pose: [-0.119, 0.053]}]}, start: [-0.084, -0.739]}   # ell
  - {name: m5, shape: {box: [0.136, 0.303, 0.200]}, start: [-1.043, -0.235]}   # bar
  - {name: m6, shape: {cylinder: [0.150, 0.200]}, start: [0.744, 1.369]}   # cylinder
  - {name: m7, shape: {cylinder: [0.191, 0.200]}, start: [-1.125, 0.518]}   # cylinder
  - {name: m8, shape: {box: [0.219, 0.189, 0.200]}, start: [-0.264, -1.160]}   # box
  - {name: m9, shape: {cylinder: [0.129, 0.200]}, start: [-0.278, -1.539]}   # cylinder
  - {name: m10, shape: {compound: [{box: [0.487, 0.119, 0.200], pose: [-0.000, -0.184]}, {box: [0.119, 0.368, 0.200], pose: [0.184, 0.060]}]}, start: [1.543, -1.406]}   # ell
