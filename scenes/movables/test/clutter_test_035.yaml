# clutter_test_035: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000048: agent_radius=0.150 movables=8 room=4.082x2.834
# feasible by reference: reference: 2 blocker(s) parked; m2 to (-0.26, 1.18); m3 to (0.11, 0.40)
name: clutter_test_035
bounds: [-2.041, -1.417, 2.041, 1.417]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.651, 0.603]
object: {name: target, shape: {cylinder: [0.083, 0.200]}, start: [-1.129, -0.980]}
goal: {center: [1.410, -0.350], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.131, 0.722, 0.200]}, start: [-0.576, 0.452]}   # bar
  - {name: m2, shape: {compound: [{box: [0.317, 0.093, 0.200], pose: [0.000, -0.112]}, {box: [0.093, 0.224, 0.200], pose: [-0.112, 0.047]}]}, start: [-1.625, -0.222]}   # ell
  - {name: m3, shape: {box: [0.095, 0.574, 0.200]}, start: [0.315, -0.965]}   # bar
  - {name: m4, shape: {box: [0.331, 0.383, 0.200]}, start: [0.763, 0.268]}   # box
  - {name: m5, shape: {box: [0.092, 0.658, 0.200]}, start: [-0.121, -0.063]}   # bar
  - {name: m6, shape: {cylinder: [0.144, 0.200]}, start: [1.467, -0.085]}   # cylinder
  - {name: m7, shape: {box: [0.512, 0.116, 0.200]}, start: [0.379, 0.945]}   # bar
  - {name: m8, shape: {compound: [{box: [0.404, 0.103, 0.200], pose: [0.000, -0.151]}, {box: [0.103, 0.301, 0.200], pose: [-0.151, 0.052]}]}, start: [1.602, 0.519]}   # ell
