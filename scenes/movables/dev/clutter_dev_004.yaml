# clutter_dev_004: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 4: agent_radius=0.210 movables=19 room=4.716x3.187
# feasible by reference: reference: 5 blocker(s) parked; m2 to (2.05, 1.22); m6 to (1.39, -0.42); m14 to (0.93, -0.43); m3 to (0.12, 0.45); m12 to (-0.73, -0.32)
name: clutter_dev_004
bounds: [-2.358, -1.594, 2.358, 1.594]
robot: robots/disc_agent_r210.urdf
agent_start: [1.374, 1.253]
object: {name: target, shape: {box: [0.255, 0.255, 0.200]}, start: [2.014, -0.006]}
goal: {center: [-1.481, 0.190], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.116, 0.341, 0.200]}, start: [-1.075, -1.153]}   # bar
  - {name: m2, shape: {cylinder: [0.177, 0.200]}, start: [1.893, 1.224]}   # cylinder
  - {name: m3, shape: {box: [0.249, 0.374, 0.200]}, start: [0.321, 0.172]}   # box
  - {name: m4, shape: {box: [0.198, 0.229, 0.200]}, start: [-1.271, -0.672]}   # box
  - {name: m5, shape: {box: [0.358, 0.180, 0.200]}, start: [2.143, -0.540]}   # box
  - {name: m6, shape: {box: [0.345, 0.362, 0.200]}, start: [1.390, -0.185]}   # box
  - {name: m7, shape: {compound: [{box: [0.373, 0.088, 0.200], pose: [0.000, 0.143]}, {box: [0.088, 0.285, 0.200], pose: [-0.143, -0.044]}]}, start: [0.914, 0.735]}   # ell
  - {name: m8, shape: {box: [0.408, 0.111, 0.200]}, start: [0.957, -1.533]}   # bar
  - {name: m9, shape: {box: [0.729, 0.116, 0.200]}, start: [1.656, -1.379]}   # bar
  - {name: m10, shape: {cylinder: [0.131, 0.200]}, start: [0.483, 1.359]}   # cylinder
  - {name: m11, shape: {box: [0.152, 0.296, 0.200]}, start: [2.123, 0.674]}   # box
  - {name: m12, shape: {box: [0.741, 0.114, 0.200]}, start: [-0.732, -0.081]}   # bar
  - {name: m13, shape: {cylinder: [0.171, 0.200]}, start: [-2.173, -0.113]}   # cylinder
  - {name: m14, shape: {box: [0.226, 0.360, 0.200]}, start: [0.926, -0.351]}   # box
  - {name: m15, shape: {box: [0.135, 0.379, 0.200]}, start: [1.748, -0.803]}   # bar
  - {name: m16, shape: {compound: [{box: [0.482, 0.113, 0.200], pose: [-0.000, 0.185]}, {box: [0.113, 0.369, 0.200], pose: [0.185, -0.057]}]}, start: [-0.220, 1.283]}   # ell
  - {name: m17, shape: {box: [0.472, 0.113, 0.200]}, start: [-1.075, 1.501]}   # bar
  - {name: m18, shape: {cylinder: [0.178, 0.200]}, start: [0.493, 0.984]}   # cylinder
  - {name: m19, shape: {cylinder: [0.176, 0.200]}, start: [-1.607, 0.783]}   # cylinder
