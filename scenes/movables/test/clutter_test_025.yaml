# clutter_test_025: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000032: agent_radius=0.250 movables=13 room=4.183x3.314
# feasible by reference: reference: 4 blocker(s) parked; m9 to (-1.12, -1.26); m1 to (-1.80, -1.17); m13 to (-0.93, 0.80); m2 to (-0.62, -0.39)
name: clutter_test_025
bounds: [-2.092, -1.657, 2.092, 1.657]
robot: robots/disc_agent_r250.urdf
agent_start: [1.691, 0.809]
object: {name: target, shape: {box: [0.245, 0.245, 0.200]}, start: [1.407, -0.036]}
goal: {center: [-1.553, 0.536], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.136, 0.200]}, start: [-1.763, 0.551]}   # cylinder
  - {name: m2, shape: {box: [0.311, 0.346, 0.200]}, start: [-0.183, 0.207]}   # box
  - {name: m3, shape: {compound: [{box: [0.337, 0.108, 0.200], pose: [-0.000, 0.115]}, {box: [0.108, 0.229, 0.200], pose: [0.115, -0.054]}]}, start: [-0.139, -1.236]}   # ell
  - {name: m4, shape: {box: [0.143, 0.619, 0.200]}, start: [-1.513, -1.281]}   # bar
  - {name: m5, shape: {box: [0.234, 0.315, 0.200]}, start: [-0.599, 0.959]}   # box
  - {name: m6, shape: {cylinder: [0.122, 0.200]}, start: [0.260, -1.126]}   # cylinder
  - {name: m7, shape: {box: [0.670, 0.124, 0.200]}, start: [-0.086, -0.606]}   # bar
  - {name: m8, shape: {box: [0.238, 0.151, 0.200]}, start: [-0.281, 0.818]}   # box
  - {name: m9, shape: {box: [0.321, 0.374, 0.200]}, start: [0.079, 0.741]}   # box
  - {name: m10, shape: {compound: [{box: [0.440, 0.089, 0.200], pose: [-0.000, -0.176]}, {box: [0.089, 0.351, 0.200], pose: [0.176, 0.045]}]}, start: [0.779, -0.886]}   # ell
  - {name: m11, shape: {cylinder: [0.081, 0.200]}, start: [-0.759, 1.422]}   # cylinder
  - {name: m12, shape: {box: [0.226, 0.394, 0.200]}, start: [1.789, -0.231]}   # box
  - {name: m13, shape: {cylinder: [0.152, 0.200]}, start: [-0.607, 0.437]}   # cylinder
