# clutter_test_022: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000028: agent_radius=0.100 movables=7 room=4.480x3.445
# feasible by reference: reference: 2 blocker(s) parked; m4 to (-0.47, 0.71); m3 to (-0.83, 0.61)
name: clutter_test_022
bounds: [-2.240, -1.723, 2.240, 1.723]
robot: robots/disc_agent_r100.urdf
agent_start: [1.198, 1.020]
object: {name: target, shape: {cylinder: [0.109, 0.200]}, start: [1.812, -0.207]}
goal: {center: [-1.640, 1.015], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.336, 0.102, 0.200], pose: [0.000, 0.117]}, {box: [0.102, 0.234, 0.200], pose: [-0.117, -0.051]}]}, start: [2.036, 0.658]}   # ell
  - {name: m2, shape: {compound: [{box: [0.303, 0.106, 0.200], pose: [-0.000, -0.099]}, {box: [0.106, 0.197, 0.200], pose: [0.099, 0.053]}]}, start: [-0.623, 1.398]}   # ell
  - {name: m3, shape: {cylinder: [0.125, 0.200]}, start: [-1.428, 0.614]}   # cylinder
  - {name: m4, shape: {box: [0.176, 0.386, 0.200]}, start: [-0.467, -0.174]}   # box
  - {name: m5, shape: {box: [0.312, 0.120, 0.200]}, start: [0.914, 0.295]}   # bar
  - {name: m6, shape: {box: [0.127, 0.447, 0.200]}, start: [1.302, 0.656]}   # bar
  - {name: m7, shape: {box: [0.320, 0.285, 0.200]}, start: [0.052, 0.908]}   # box
