# clutter_test2_003: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000003: agent_radius=0.160 movables=14 room=3.129x2.649
# feasible by reference: reference: 3 blocker(s) parked; m8 to (-0.24, 0.59); m2 to (1.31, -1.13); m9 to (0.79, 0.63)
name: clutter_test2_003
bounds: [-1.565, -1.325, 1.565, 1.325]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.934, -0.961]
object: {name: target, shape: {box: [0.190, 0.190, 0.200]}, start: [-1.273, 0.246]}
goal: {center: [0.794, -0.173], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.244, 0.355, 0.200]}, start: [-1.390, -0.496]}   # box
  - {name: m2, shape: {box: [0.239, 0.388, 0.200]}, start: [0.866, -0.050]}   # box
  - {name: m3, shape: {cylinder: [0.131, 0.200]}, start: [-0.054, 0.932]}   # cylinder
  - {name: m4, shape: {compound: [{box: [0.300, 0.092, 0.200], pose: [-0.000, -0.104]}, {box: [0.092, 0.208, 0.200], pose: [0.104, 0.046]}]}, start: [0.539, -0.419]}   # ell
  - {name: m5, shape: {box: [0.249, 0.235, 0.200]}, start: [1.418, 0.188]}   # box
  - {name: m6, shape: {box: [0.708, 0.147, 0.200]}, start: [-0.228, 1.228]}   # bar
  - {name: m7, shape: {box: [0.365, 0.259, 0.200]}, start: [0.155, -0.512]}   # box
  - {name: m8, shape: {cylinder: [0.146, 0.200]}, start: [-0.242, 0.315]}   # cylinder
  - {name: m9, shape: {compound: [{box: [0.337, 0.118, 0.200], pose: [-0.000, -0.110]}, {box: [0.118, 0.219, 0.200], pose: [0.110, 0.059]}]}, start: [0.831, 0.393]}   # ell
  - {name: m10, shape: {box: [0.360, 0.349, 0.200]}, start: [0.369, 0.748]}   # box
  - {name: m11, shape: {cylinder: [0.137, 0.200]}, start: [0.175, -0.085]}   # cylinder
  - {name: m12, shape: {box: [0.097, 0.386, 0.200]}, start: [-0.552, -0.657]}   # bar
  - {name: m13, shape: {box: [0.170, 0.207, 0.200]}, start: [-0.341, -1.079]}   # box
  - {name: m14, shape: {compound: [{box: [0.498, 0.120, 0.200], pose: [0.000, -0.189]}, {box: [0.120, 0.378, 0.200], pose: [-0.189, 0.060]}]}, start: [1.242, 0.951]}   # ell
