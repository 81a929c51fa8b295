# clutter_test_021: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000027: agent_radius=0.200 movables=5 room=3.168x2.615
# feasible by reference: reference: 0 blocker(s) parked
name: clutter_test_021
bounds: [-1.584, -1.308, 1.584, 1.308]
robot: robots/disc_agent_r200.urdf
agent_start: [1.208, -0.019]
object: {name: target, shape: {cylinder: [0.174, 0.200]}, start: [1.246, 0.531]}
goal: {center: [-1.107, -0.145], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.556, 0.081, 0.200]}, start: [0.224, -0.692]}   # bar
  - {name: m2, shape: {compound: [{box: [0.456, 0.096, 0.200], pose: [0.000, 0.180]}, {box: [0.096, 0.360, 0.200], pose: [-0.180, -0.048]}]}, start: [-1.175, 0.925]}   # ell
  - {name: m3, shape: {cylinder: [0.116, 0.200]}, start: [-0.479, 1.043]}   # cylinder
  - {name: m4, shape: {box: [0.172, 0.240, 0.200]}, start: [0.175, 1.151]}   # box
  - {name: m5, shape: {cylinder: [0.157, 0.200]}, start: [0.893, 1.144]}   # cylinder
