# clutter_test2_014: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000021: agent_radius=0.110 movables=8 room=3.747x2.995
# feasible by reference: reference: 2 blocker(s) parked; m6 to (-0.16, 0.98); m3 to (0.70, -1.08)
name: clutter_test2_014
bounds: [-1.874, -1.498, 1.874, 1.498]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.172, 1.098]
object: {name: target, shape: {cylinder: [0.092, 0.200]}, start: [-1.249, -0.242]}
goal: {center: [1.132, -0.083], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.260, 0.228, 0.200]}, start: [0.111, 0.324]}   # box
  - {name: m2, shape: {box: [0.265, 0.374, 0.200]}, start: [0.421, 1.031]}   # box
  - {name: m3, shape: {box: [0.325, 0.335, 0.200]}, start: [0.698, -0.002]}   # box
  - {name: m4, shape: {box: [0.158, 0.310, 0.200]}, start: [0.807, 1.188]}   # box
  - {name: m5, shape: {compound: [{box: [0.349, 0.094, 0.200], pose: [-0.000, -0.128]}, {box: [0.094, 0.255, 0.200], pose: [0.128, 0.047]}]}, start: [-0.541, 0.527]}   # ell
  - {name: m6, shape: {compound: [{box: [0.430, 0.106, 0.200], pose: [0.000, 0.162]}, {box: [0.106, 0.324, 0.200], pose: [-0.162, -0.053]}]}, start: [-1.039, 0.539]}   # ell
  - {name: m7, shape: {box: [0.207, 0.317, 0.200]}, start: [1.207, -0.789]}   # box
  - {name: m8, shape: {box: [0.289, 0.354, 0.200]}, start: [-1.555, 0.487]}   # box
