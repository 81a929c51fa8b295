# clutter_test2_006: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000008: agent_radius=0.240 movables=12 room=4.775x2.877
# feasible by reference: reference: 5 blocker(s) parked; m7 to (-0.54, -1.36); m9 to (-0.01, -0.59); m2 to (-0.47, -0.57); m12 to (2.19, -0.25); m6 to (2.13, 0.19)
name: clutter_test2_006
bounds: [-2.388, -1.439, 2.388, 1.439]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.698, 0.418]
object: {name: target, shape: {cylinder: [0.166, 0.200]}, start: [-1.870, -0.163]}
goal: {center: [1.909, 0.744], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.101, 0.308, 0.200]}, start: [0.930, -0.873]}   # bar
  - {name: m2, shape: {cylinder: [0.180, 0.200]}, start: [1.255, -0.208]}   # cylinder
  - {name: m3, shape: {box: [0.519, 0.086, 0.200]}, start: [0.480, 1.297]}   # bar
  - {name: m4, shape: {cylinder: [0.138, 0.200]}, start: [-1.248, 1.095]}   # cylinder
  - {name: m5, shape: {box: [0.140, 0.370, 0.200]}, start: [0.866, 0.815]}   # bar
  - {name: m6, shape: {box: [0.086, 0.303, 0.200]}, start: [1.888, 0.186]}   # bar
  - {name: m7, shape: {box: [0.434, 0.117, 0.200]}, start: [-0.377, -0.005]}   # bar
  - {name: m8, shape: {compound: [{box: [0.431, 0.116, 0.200], pose: [0.000, 0.158]}, {box: [0.116, 0.315, 0.200], pose: [-0.158, -0.058]}]}, start: [1.811, -0.810]}   # ell
  - {name: m9, shape: {compound: [{box: [0.454, 0.112, 0.200], pose: [0.000, -0.171]}, {box: [0.112, 0.342, 0.200], pose: [-0.171, 0.056]}]}, start: [-0.007, -0.549]}   # ell
  - {name: m10, shape: {cylinder: [0.193, 0.200]}, start: [0.186, 0.815]}   # cylinder
  - {name: m11, shape: {box: [0.270, 0.159, 0.200]}, start: [2.231, 0.991]}   # box
  - {name: m12, shape: {box: [0.332, 0.359, 0.200]}, start: [1.909, -0.207]}   # box
