# clutter_test_040: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000053: agent_radius=0.100 movables=11 room=4.892x3.369
# feasible by reference: reference: 2 blocker(s) parked; m3 to (0.02, -0.95); m4 to (-1.58, 1.23)
name: clutter_test_040
bounds: [-2.446, -1.685, 2.446, 1.685]
robot: robots/disc_agent_r100.urdf
agent_start: [1.707, -1.251]
object: {name: target, shape: {cylinder: [0.090, 0.200]}, start: [1.548, 0.422]}
goal: {center: [-1.814, -0.597], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.096, 0.402, 0.200]}, start: [-2.019, 0.469]}   # bar
  - {name: m2, shape: {cylinder: [0.118, 0.200]}, start: [0.487, 0.874]}   # cylinder
  - {name: m3, shape: {box: [0.136, 0.550, 0.200]}, start: [0.024, 0.134]}   # bar
  - {name: m4, shape: {compound: [{box: [0.310, 0.105, 0.200], pose: [0.000, -0.103]}, {box: [0.105, 0.205, 0.200], pose: [-0.103, 0.053]}]}, start: [-1.700, 0.273]}   # ell
  - {name: m5, shape: {box: [0.222, 0.331, 0.200]}, start: [0.758, -1.032]}   # box
  - {name: m6, shape: {compound: [{box: [0.414, 0.089, 0.200], pose: [-0.000, 0.162]}, {box: [0.089, 0.325, 0.200], pose: [0.162, -0.045]}]}, start: [-1.980, 1.219]}   # ell
  - {name: m7, shape: {compound: [{box: [0.380, 0.091, 0.200], pose: [-0.000, -0.145]}, {box: [0.091, 0.289, 0.200], pose: [0.145, 0.046]}]}, start: [0.084, 1.141]}   # ell
  - {name: m8, shape: {compound: [{box: [0.426, 0.107, 0.200], pose: [-0.000, 0.160]}, {box: [0.107, 0.319, 0.200], pose: [0.160, -0.054]}]}, start: [-1.886, -1.212]}   # ell
  - {name: m9, shape: {box: [0.377, 0.096, 0.200]}, start: [1.814, 1.347]}   # bar
  - {name: m10, shape: {cylinder: [0.102, 0.200]}, start: [-1.304, 1.447]}   # cylinder
  - {name: m11, shape: {cylinder: [0.161, 0.200]}, start: [-0.669, -0.100]}   # cylinder
