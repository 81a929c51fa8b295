# clutter_test2_019: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000026: agent_radius=0.100 movables=16 room=3.138x3.434
# feasible by reference: reference: 3 blocker(s) parked; m4 to (0.96, 1.03); m6 to (-0.60, 0.00); m5 to (0.67, -1.24)
name: clutter_test2_019
bounds: [-1.569, -1.717, 1.569, 1.717]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.893, 0.509]
object: {name: target, shape: {cylinder: [0.077, 0.200]}, start: [-0.912, -0.857]}
goal: {center: [0.951, -0.069], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.186, 0.200]}, start: [1.143, -1.164]}   # cylinder
  - {name: m2, shape: {box: [0.275, 0.183, 0.200]}, start: [-0.033, -0.331]}   # box
  - {name: m3, shape: {box: [0.336, 0.269, 0.200]}, start: [-0.771, 1.061]}   # box
  - {name: m4, shape: {box: [0.151, 0.372, 0.200]}, start: [-0.325, -0.568]}   # box
  - {name: m5, shape: {compound: [{box: [0.492, 0.095, 0.200], pose: [0.000, -0.199]}, {box: [0.095, 0.397, 0.200], pose: [-0.199, 0.048]}]}, start: [0.665, -0.917]}   # ell
  - {name: m6, shape: {cylinder: [0.142, 0.200]}, start: [-0.723, 0.002]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.463, 0.093, 0.200], pose: [-0.000, 0.185]}, {box: [0.093, 0.370, 0.200], pose: [0.185, -0.047]}]}, start: [-0.849, -1.288]}   # ell
  - {name: m8, shape: {box: [0.328, 0.273, 0.200]}, start: [1.312, 0.709]}   # box
  - {name: m9, shape: {box: [0.439, 0.081, 0.200]}, start: [0.180, 0.309]}   # bar
  - {name: m10, shape: {box: [0.115, 0.702, 0.200]}, start: [-1.476, 0.538]}   # bar
  - {name: m11, shape: {box: [0.798, 0.110, 0.200]}, start: [0.015, 1.200]}   # bar
  - {name: m12, shape: {box: [0.283, 0.195, 0.200]}, start: [-1.219, -0.177]}   # box
  - {name: m13, shape: {cylinder: [0.181, 0.200]}, start: [0.012, 0.678]}   # cylinder
  - {name: m14, shape: {cylinder: [0.200, 0.200]}, start: [-0.093, -1.281]}   # cylinder
  - {name: m15, shape: {box: [0.191, 0.251, 0.200]}, start: [-1.114, 0.974]}   # box
  - {name: m16, shape: {box: [0.332, 0.157, 0.200]}, start: [0.657, 0.534]}   # box
