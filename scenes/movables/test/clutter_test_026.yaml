# clutter_test_026: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000034: agent_radius=0.120 movables=20 room=3.356x3.999
# feasible by reference: reference: 3 blocker(s) parked; m16 to (-0.49, 0.91); m6 to (0.88, 1.24); m18 to (-0.09, 0.13)
name: clutter_test_026
bounds: [-1.678, -2.000, 1.678, 2.000]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.334, -1.036]
object: {name: target, shape: {box: [0.276, 0.276, 0.200]}, start: [-1.131, -0.280]}
goal: {center: [1.081, 0.072], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.212, 0.201, 0.200]}, start: [0.556, -1.494]}   # box
  - {name: m2, shape: {box: [0.435, 0.141, 0.200]}, start: [1.070, -1.378]}   # bar
  - {name: m3, shape: {cylinder: [0.084, 0.200]}, start: [0.185, -1.837]}   # cylinder
  - {name: m4, shape: {box: [0.393, 0.328, 0.200]}, start: [1.288, 0.992]}   # box
  - {name: m5, shape: {compound: [{box: [0.441, 0.101, 0.200], pose: [0.000, 0.170]}, {box: [0.101, 0.340, 0.200], pose: [-0.170, -0.051]}]}, start: [-0.936, 0.436]}   # ell
  - {name: m6, shape: {box: [0.143, 0.565, 0.200]}, start: [0.319, 0.158]}   # bar
  - {name: m7, shape: {box: [0.687, 0.101, 0.200]}, start: [1.060, -1.000]}   # bar
  - {name: m8, shape: {compound: [{box: [0.447, 0.104, 0.200], pose: [0.000, 0.172]}, {box: [0.104, 0.343, 0.200], pose: [-0.172, -0.052]}]}, start: [0.058, -1.266]}   # ell
  - {name: m9, shape: {box: [0.171, 0.394, 0.200]}, start: [-1.464, 1.682]}   # box
  - {name: m10, shape: {box: [0.371, 0.375, 0.200]}, start: [-0.023, 0.657]}   # box
  - {name: m11, shape: {box: [0.560, 0.092, 0.200]}, start: [0.481, 0.963]}   # bar
  - {name: m12, shape: {box: [0.101, 0.528, 0.200]}, start: [-1.508, -1.489]}   # bar
  - {name: m13, shape: {box: [0.733, 0.136, 0.200]}, start: [0.723, 1.787]}   # bar
  - {name: m14, shape: {compound: [{box: [0.478, 0.104, 0.200], pose: [0.000, -0.187]}, {box: [0.104, 0.374, 0.200], pose: [-0.187, 0.052]}]}, start: [-0.170, 1.705]}   # ell
  - {name: m15, shape: {compound: [{box: [0.418, 0.087, 0.200], pose: [0.000, -0.165]}, {box: [0.087, 0.331, 0.200], pose: [-0.165, 0.044]}]}, start: [1.465, -0.418]}   # ell
  - {name: m16, shape: {compound: [{box: [0.394, 0.107, 0.200], pose: [0.000, 0.144]}, {box: [0.107, 0.287, 0.200], pose: [-0.144, -0.054]}]}, start: [-0.607, -0.328]}   # ell
  - {name: m17, shape: {cylinder: [0.118, 0.200]}, start: [0.553, 0.093]}   # cylinder
  - {name: m18, shape: {compound: [{box: [0.481, 0.097, 0.200], pose: [0.000, -0.192]}, {box: [0.097, 0.384, 0.200], pose: [-0.192, 0.049]}]}, start: [-0.093, -0.311]}   # ell
  - {name: m19, shape: {cylinder: [0.164, 0.200]}, start: [-1.038, -1.375]}   # cylinder
  - {name: m20, shape: {box: [0.299, 0.175, 0.200]}, start: [-0.200, -1.778]}   # box
