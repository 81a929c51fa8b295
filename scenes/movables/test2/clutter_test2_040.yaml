# clutter_test2_040: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000053: agent_radius=0.170 movables=11 room=4.039x2.937
# feasible by reference: reference: 2 blocker(s) parked; m4 to (0.85, 1.30); m3 to (-0.64, -0.77)
name: clutter_test2_040
bounds: [-2.019, -1.469, 2.019, 1.469]
robot: robots/disc_agent_r170.urdf
agent_start: [1.193, -0.884]
object: {name: target, shape: {box: [0.265, 0.265, 0.200]}, start: [1.189, 0.329]}
goal: {center: [-1.047, 0.480], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.171, 0.200]}, start: [-0.052, -0.858]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.333, 0.101, 0.200], pose: [-0.000, -0.116]}, {box: [0.101, 0.232, 0.200], pose: [0.116, 0.051]}]}, start: [1.636, -0.269]}   # ell
  - {name: m3, shape: {box: [0.173, 0.155, 0.200]}, start: [-0.637, -0.172]}   # box
  - {name: m4, shape: {cylinder: [0.150, 0.200]}, start: [0.928, -0.099]}   # cylinder
  - {name: m5, shape: {box: [0.155, 0.361, 0.200]}, start: [-1.342, -1.158]}   # box
  - {name: m6, shape: {compound: [{box: [0.496, 0.104, 0.200], pose: [0.000, -0.196]}, {box: [0.104, 0.392, 0.200], pose: [-0.196, 0.052]}]}, start: [-1.620, 0.462]}   # ell
  - {name: m7, shape: {compound: [{box: [0.463, 0.103, 0.200], pose: [-0.000, 0.180]}, {box: [0.103, 0.360, 0.200], pose: [0.180, -0.052]}]}, start: [1.781, 0.508]}   # ell
  - {name: m8, shape: {box: [0.145, 0.521, 0.200]}, start: [0.388, -1.001]}   # bar
  - {name: m9, shape: {box: [0.342, 0.166, 0.200]}, start: [1.470, 0.920]}   # box
  - {name: m10, shape: {compound: [{box: [0.500, 0.108, 0.200], pose: [0.000, 0.196]}, {box: [0.108, 0.392, 0.200], pose: [-0.196, -0.054]}]}, start: [-1.197, 1.197]}   # ell
  - {name: m11, shape: {cylinder: [0.092, 0.200]}, start: [-0.615, -1.176]}   # cylinder
