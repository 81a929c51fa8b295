# clutter_test_030: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000042: agent_radius=0.220 movables=10 room=4.984x3.909
# feasible by reference: reference: 2 blocker(s) parked; m5 to (0.27, -0.28); m8 to (-1.44, -0.18)
name: clutter_test_030
bounds: [-2.492, -1.955, 2.492, 1.955]
robot: robots/disc_agent_r220.urdf
agent_start: [1.413, 0.985]
object: {name: target, shape: {cylinder: [0.110, 0.200]}, start: [1.974, 0.886]}
goal: {center: [-1.859, 0.599], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.283, 0.284, 0.200]}, start: [2.147, -1.265]}   # box
  - {name: m2, shape: {box: [0.379, 0.284, 0.200]}, start: [-1.715, -0.592]}   # box
  - {name: m3, shape: {cylinder: [0.179, 0.200]}, start: [1.109, -0.194]}   # cylinder
  - {name: m4, shape: {box: [0.278, 0.248, 0.200]}, start: [-0.537, -0.577]}   # box
  - {name: m5, shape: {cylinder: [0.149, 0.200]}, start: [0.873, 0.845]}   # cylinder
  - {name: m6, shape: {box: [0.180, 0.359, 0.200]}, start: [0.363, 1.540]}   # box
  - {name: m7, shape: {compound: [{box: [0.316, 0.099, 0.200], pose: [-0.000, -0.109]}, {box: [0.099, 0.217, 0.200], pose: [0.109, 0.050]}]}, start: [0.266, -0.870]}   # ell
  - {name: m8, shape: {cylinder: [0.117, 0.200]}, start: [-1.440, 0.984]}   # cylinder
  - {name: m9, shape: {compound: [{box: [0.353, 0.118, 0.200], pose: [0.000, -0.118]}, {box: [0.118, 0.235, 0.200], pose: [-0.118, 0.059]}]}, start: [1.959, -0.690]}   # ell
  - {name: m10, shape: {cylinder: [0.196, 0.200]}, start: [-0.583, -1.583]}   # cylinder
