# clutter_test2_030: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000039: agent_radius=0.190 movables=16 room=4.084x3.575
# feasible by reference: reference: 6 blocker(s) parked; m10 to (-0.84, 1.20); m8 to (-0.27, 1.12); m9 to (1.93, 0.83); m16 to (1.69, -0.54); m1 to (0.73, -0.82); m14 to (0.78, 0.92)
name: clutter_test2_030
bounds: [-2.042, -1.788, 2.042, 1.788]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.291, -1.459]
object: {name: target, shape: {cylinder: [0.116, 0.200]}, start: [-1.320, -0.119]}
goal: {center: [1.217, -1.015], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.167, 0.200]}, start: [0.808, -0.542]}   # cylinder
  - {name: m2, shape: {box: [0.352, 0.254, 0.200]}, start: [1.206, 0.611]}   # box
  - {name: m3, shape: {box: [0.318, 0.109, 0.200]}, start: [0.646, 1.461]}   # bar
  - {name: m4, shape: {box: [0.210, 0.345, 0.200]}, start: [-1.432, 0.836]}   # box
  - {name: m5, shape: {box: [0.545, 0.121, 0.200]}, start: [0.253, 1.187]}   # bar
  - {name: m6, shape: {compound: [{box: [0.343, 0.096, 0.200], pose: [-0.000, -0.124]}, {box: [0.096, 0.247, 0.200], pose: [0.124, 0.048]}]}, start: [-0.320, -1.435]}   # ell
  - {name: m7, shape: {box: [0.465, 0.093, 0.200]}, start: [1.563, 1.189]}   # bar
  - {name: m8, shape: {box: [0.369, 0.171, 0.200]}, start: [0.454, -0.035]}   # box
  - {name: m9, shape: {cylinder: [0.093, 0.200]}, start: [0.173, -0.369]}   # cylinder
  - {name: m10, shape: {box: [0.232, 0.254, 0.200]}, start: [-0.844, -0.442]}   # box
  - {name: m11, shape: {cylinder: [0.176, 0.200]}, start: [0.275, 0.716]}   # cylinder
  - {name: m12, shape: {cylinder: [0.095, 0.200]}, start: [-0.972, -1.589]}   # cylinder
  - {name: m13, shape: {compound: [{box: [0.445, 0.116, 0.200], pose: [-0.000, -0.165]}, {box: [0.116, 0.329, 0.200], pose: [0.165, 0.058]}]}, start: [-0.327, -0.988]}   # ell
  - {name: m14, shape: {compound: [{box: [0.324, 0.097, 0.200], pose: [0.000, -0.114]}, {box: [0.097, 0.227, 0.200], pose: [-0.114, 0.049]}]}, start: [0.938, -1.197]}   # ell
  - {name: m15, shape: {box: [0.155, 0.368, 0.200]}, start: [0.458, -1.318]}   # box
  - {name: m16, shape: {box: [0.634, 0.144, 0.200]}, start: [1.647, -0.535]}   # bar
