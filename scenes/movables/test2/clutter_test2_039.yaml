# clutter_test2_039: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000050: agent_radius=0.250 movables=8 room=3.368x3.421
# feasible by reference: reference: 5 blocker(s) parked; m4 to (0.87, -1.21); m2 to (-1.18, -1.27); m8 to (-0.76, -0.15); m1 to (-0.94, -1.36); m5 to (-0.63, 0.75)
name: clutter_test2_039
bounds: [-1.684, -1.711, 1.684, 1.711]
robot: robots/disc_agent_r250.urdf
agent_start: [1.202, 0.697]
object: {name: target, shape: {cylinder: [0.075, 0.200]}, start: [1.278, -0.838]}
goal: {center: [-1.171, 1.303], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.095, 0.450, 0.200]}, start: [-1.456, -0.721]}   # bar
  - {name: m2, shape: {cylinder: [0.151, 0.200]}, start: [-1.177, -0.705]}   # cylinder
  - {name: m3, shape: {box: [0.490, 0.118, 0.200]}, start: [-0.636, 1.322]}   # bar
  - {name: m4, shape: {box: [0.552, 0.115, 0.200]}, start: [1.394, -0.609]}   # bar
  - {name: m5, shape: {box: [0.585, 0.092, 0.200]}, start: [-0.833, 0.747]}   # bar
  - {name: m6, shape: {cylinder: [0.113, 0.200]}, start: [0.920, 1.407]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.321, 0.103, 0.200], pose: [-0.000, 0.109]}, {box: [0.103, 0.218, 0.200], pose: [0.109, -0.052]}]}, start: [0.816, -1.522]}   # ell
  - {name: m8, shape: {cylinder: [0.144, 0.200]}, start: [-0.841, -0.151]}   # cylinder
