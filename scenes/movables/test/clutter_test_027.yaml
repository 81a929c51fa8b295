# clutter_test_027: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000035: agent_radius=0.190 movables=18 room=4.782x2.955
# feasible by reference: reference: 4 blocker(s) parked; m15 to (-0.45, -0.50); m5 to (-0.57, -0.84); m3 to (1.04, 1.21); m14 to (-1.67, -0.89)
name: clutter_test_027
bounds: [-2.391, -1.478, 2.391, 1.478]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.280, 0.305]
object: {name: target, shape: {box: [0.287, 0.287, 0.200]}, start: [-2.080, 0.787]}
goal: {center: [1.472, 0.654], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.173, 0.238, 0.200]}, start: [0.413, -1.039]}   # box
  - {name: m2, shape: {cylinder: [0.148, 0.200]}, start: [-1.303, -0.844]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.400, 0.087, 0.200], pose: [0.000, 0.157]}, {box: [0.087, 0.313, 0.200], pose: [-0.157, -0.044]}]}, start: [0.844, 0.928]}   # ell
  - {name: m4, shape: {cylinder: [0.141, 0.200]}, start: [0.013, 0.121]}   # cylinder
  - {name: m5, shape: {box: [0.230, 0.299, 0.200]}, start: [-0.806, 0.961]}   # box
  - {name: m6, shape: {compound: [{box: [0.351, 0.084, 0.200], pose: [0.000, 0.133]}, {box: [0.084, 0.267, 0.200], pose: [-0.133, -0.042]}]}, start: [0.970, 0.348]}   # ell
  - {name: m7, shape: {cylinder: [0.156, 0.200]}, start: [0.233, 1.250]}   # cylinder
  - {name: m8, shape: {compound: [{box: [0.361, 0.089, 0.200], pose: [0.000, -0.136]}, {box: [0.089, 0.272, 0.200], pose: [-0.136, 0.045]}]}, start: [0.929, -1.111]}   # ell
  - {name: m9, shape: {cylinder: [0.108, 0.200]}, start: [-0.182, -0.305]}   # cylinder
  - {name: m10, shape: {box: [0.259, 0.169, 0.200]}, start: [0.106, -1.168]}   # box
  - {name: m11, shape: {box: [0.656, 0.116, 0.200]}, start: [-1.966, -1.394]}   # bar
  - {name: m12, shape: {cylinder: [0.144, 0.200]}, start: [-1.907, -0.238]}   # cylinder
  - {name: m13, shape: {box: [0.247, 0.191, 0.200]}, start: [2.090, -0.347]}   # box
  - {name: m14, shape: {box: [0.352, 0.123, 0.200]}, start: [1.730, 0.594]}   # bar
  - {name: m15, shape: {cylinder: [0.153, 0.200]}, start: [-0.765, 0.498]}   # cylinder
  - {name: m16, shape: {box: [0.316, 0.340, 0.200]}, start: [1.618, 1.279]}   # box
  - {name: m17, shape: {box: [0.121, 0.455, 0.200]}, start: [0.177, -0.416]}   # bar
  - {name: m18, shape: {box: [0.225, 0.306, 0.200]}, start: [1.941, 0.302]}   # box
