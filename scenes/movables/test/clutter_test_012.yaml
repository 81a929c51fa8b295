# clutter_test_012: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000015: agent_radius=0.220 movables=17 room=4.100x3.624
# feasible by reference: reference: 6 blocker(s) parked; m5 to (0.99, -1.37); m15 to (-1.60, -1.25); m3 to (0.05, -1.19); m12 to (-0.96, -1.43); m10 to (0.63, 0.19); m8 to (0.45, 0.14)
name: clutter_test_012
bounds: [-2.050, -1.812, 2.050, 1.812]
robot: robots/disc_agent_r220.urdf
agent_start: [1.369, 0.146]
object: {name: target, shape: {box: [0.225, 0.225, 0.200]}, start: [1.661, 1.106]}
goal: {center: [-1.039, 0.339], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.240, 0.360, 0.200]}, start: [-0.432, -0.215]}   # box
  - {name: m2, shape: {cylinder: [0.124, 0.200]}, start: [1.336, -0.467]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.384, 0.089, 0.200], pose: [0.000, -0.148]}, {box: [0.089, 0.295, 0.200], pose: [-0.148, 0.045]}]}, start: [-0.346, 1.206]}   # ell
  - {name: m4, shape: {cylinder: [0.144, 0.200]}, start: [1.868, -1.382]}   # cylinder
  - {name: m5, shape: {box: [0.318, 0.275, 0.200]}, start: [1.827, 0.266]}   # box
  - {name: m6, shape: {box: [0.312, 0.227, 0.200]}, start: [0.433, -1.356]}   # box
  - {name: m7, shape: {compound: [{box: [0.374, 0.119, 0.200], pose: [0.000, -0.128]}, {box: [0.119, 0.255, 0.200], pose: [-0.128, 0.060]}]}, start: [0.050, -0.525]}   # ell
  - {name: m8, shape: {box: [0.103, 0.692, 0.200]}, start: [0.570, 0.984]}   # bar
  - {name: m9, shape: {box: [0.393, 0.335, 0.200]}, start: [-1.462, 1.347]}   # box
  - {name: m10, shape: {box: [0.145, 0.636, 0.200]}, start: [0.627, 0.230]}   # bar
  - {name: m11, shape: {compound: [{box: [0.475, 0.086, 0.200], pose: [-0.000, -0.195]}, {box: [0.086, 0.389, 0.200], pose: [0.195, 0.043]}]}, start: [-1.783, -0.590]}   # ell
  - {name: m12, shape: {compound: [{box: [0.362, 0.093, 0.200], pose: [0.000, 0.135]}, {box: [0.093, 0.269, 0.200], pose: [-0.135, -0.047]}]}, start: [0.196, 1.087]}   # ell
  - {name: m13, shape: {box: [0.275, 0.278, 0.200]}, start: [-1.648, 0.617]}   # box
  - {name: m14, shape: {box: [0.223, 0.349, 0.200]}, start: [-1.344, 0.961]}   # box
  - {name: m15, shape: {box: [0.283, 0.193, 0.200]}, start: [-0.565, 0.669]}   # box
  - {name: m16, shape: {compound: [{box: [0.361, 0.114, 0.200], pose: [-0.000, -0.124]}, {box: [0.114, 0.247, 0.200], pose: [0.124, 0.057]}]}, start: [0.556, -0.920]}   # ell
  - {name: m17, shape: {box: [0.383, 0.294, 0.200]}, start: [-0.804, -1.644]}   # box
