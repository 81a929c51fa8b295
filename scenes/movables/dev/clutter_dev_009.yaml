# clutter_dev_009: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 11: agent_radius=0.120 movables=13 room=3.260x2.551
# feasible by reference: reference: 4 blocker(s) parked; m11 to (0.88, 0.00); m6 to (0.07, 0.69); m10 to (-0.37, -0.74); m3 to (0.43, -0.79)
name: clutter_dev_009
bounds: [-1.630, -1.276, 1.630, 1.276]
robot: robots/disc_agent_r120.urdf
agent_start: [1.232, 0.830]
object: {name: target, shape: {box: [0.172, 0.172, 0.200]}, start: [1.152, -0.468]}
goal: {center: [-0.856, 0.216], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.379, 0.270, 0.200]}, start: [-1.139, 0.716]}   # box
  - {name: m2, shape: {box: [0.566, 0.117, 0.200]}, start: [0.311, 0.228]}   # bar
  - {name: m3, shape: {compound: [{box: [0.384, 0.108, 0.200], pose: [0.000, 0.138]}, {box: [0.108, 0.276, 0.200], pose: [-0.138, -0.054]}]}, start: [0.432, -0.509]}   # ell
  - {name: m4, shape: {cylinder: [0.102, 0.200]}, start: [0.332, 0.527]}   # cylinder
  - {name: m5, shape: {box: [0.130, 0.654, 0.200]}, start: [-1.394, -0.771]}   # bar
  - {name: m6, shape: {cylinder: [0.098, 0.200]}, start: [-0.014, -0.670]}   # cylinder
  - {name: m7, shape: {cylinder: [0.173, 0.200]}, start: [0.832, 0.555]}   # cylinder
  - {name: m8, shape: {cylinder: [0.180, 0.200]}, start: [-0.663, 0.708]}   # cylinder
  - {name: m9, shape: {box: [0.618, 0.124, 0.200]}, start: [-0.593, -1.033]}   # bar
  - {name: m10, shape: {cylinder: [0.152, 0.200]}, start: [-0.370, -0.537]}   # cylinder
  - {name: m11, shape: {box: [0.309, 0.156, 0.200]}, start: [1.244, 0.321]}   # box
  - {name: m12, shape: {compound: [{box: [0.424, 0.091, 0.200], pose: [-0.000, 0.166]}, {box: [0.091, 0.333, 0.200], pose: [0.166, -0.046]}]}, start: [0.136, 0.929]}   # ell
  - {name: m13, shape: {box: [0.250, 0.332, 0.200]}, start: [-1.039, 0.243]}   # box
