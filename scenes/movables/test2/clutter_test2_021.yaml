# clutter_test2_021: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000028: agent_radius=0.130 movables=11 room=4.291x3.441
# feasible by reference: reference: 3 blocker(s) parked; m10 to (0.02, -1.03); m9 to (-0.14, -0.38); m5 to (-0.20, -1.26)
name: clutter_test2_021
bounds: [-2.146, -1.721, 2.146, 1.721]
robot: robots/disc_agent_r130.urdf
agent_start: [1.819, -0.573]
object: {name: target, shape: {cylinder: [0.104, 0.200]}, start: [1.731, 0.876]}
goal: {center: [-1.247, -0.986], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.252, 0.373, 0.200]}, start: [-1.741, -0.539]}   # box
  - {name: m2, shape: {box: [0.211, 0.263, 0.200]}, start: [-1.946, 0.804]}   # box
  - {name: m3, shape: {cylinder: [0.089, 0.200]}, start: [1.204, 0.026]}   # cylinder
  - {name: m4, shape: {compound: [{box: [0.446, 0.086, 0.200], pose: [0.000, 0.180]}, {box: [0.086, 0.360, 0.200], pose: [-0.180, -0.043]}]}, start: [0.490, -0.615]}   # ell
  - {name: m5, shape: {box: [0.333, 0.220, 0.200]}, start: [-0.958, 0.099]}   # box
  - {name: m6, shape: {compound: [{box: [0.340, 0.115, 0.200], pose: [-0.000, -0.113]}, {box: [0.115, 0.225, 0.200], pose: [0.113, 0.058]}]}, start: [-1.568, 0.333]}   # ell
  - {name: m7, shape: {cylinder: [0.086, 0.200]}, start: [-1.488, -0.028]}   # cylinder
  - {name: m8, shape: {compound: [{box: [0.415, 0.084, 0.200], pose: [-0.000, -0.165]}, {box: [0.084, 0.331, 0.200], pose: [0.165, 0.042]}]}, start: [1.242, -0.716]}   # ell
  - {name: m9, shape: {compound: [{box: [0.377, 0.091, 0.200], pose: [0.000, 0.143]}, {box: [0.091, 0.286, 0.200], pose: [-0.143, -0.046]}]}, start: [-0.535, 0.376]}   # ell
  - {name: m10, shape: {box: [0.491, 0.136, 0.200]}, start: [0.218, 0.531]}   # bar
  - {name: m11, shape: {cylinder: [0.186, 0.200]}, start: [0.371, 1.483]}   # cylinder
