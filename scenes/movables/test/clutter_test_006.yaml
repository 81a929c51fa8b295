# clutter_test_006: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000009: agent_radius=0.230 movables=10 room=4.860x3.585
# feasible by reference: reference: 4 blocker(s) parked; m6 to (0.51, 0.38); m8 to (0.64, 0.69); m4 to (1.79, 1.49); m9 to (0.13, 0.42)
name: clutter_test_006
bounds: [-2.430, -1.793, 2.430, 1.793]
robot: robots/disc_agent_r230.urdf
agent_start: [1.798, 0.248]
object: {name: target, shape: {box: [0.168, 0.168, 0.200]}, start: [1.431, -0.913]}
goal: {center: [-1.954, 0.784], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.316, 0.245, 0.200]}, start: [-0.246, 0.667]}   # box
  - {name: m2, shape: {box: [0.386, 0.118, 0.200]}, start: [1.903, -1.479]}   # bar
  - {name: m3, shape: {box: [0.228, 0.212, 0.200]}, start: [1.546, 0.825]}   # box
  - {name: m4, shape: {cylinder: [0.131, 0.200]}, start: [-0.413, -0.591]}   # cylinder
  - {name: m5, shape: {cylinder: [0.142, 0.200]}, start: [-0.949, 1.012]}   # cylinder
  - {name: m6, shape: {box: [0.303, 0.302, 0.200]}, start: [0.955, -1.224]}   # box
  - {name: m7, shape: {cylinder: [0.096, 0.200]}, start: [0.998, 1.276]}   # cylinder
  - {name: m8, shape: {box: [0.199, 0.210, 0.200]}, start: [0.524, -0.990]}   # box
  - {name: m9, shape: {box: [0.348, 0.392, 0.200]}, start: [-1.671, 0.256]}   # box
  - {name: m10, shape: {box: [0.118, 0.643, 0.200]}, start: [-2.035, -1.080]}   # bar
