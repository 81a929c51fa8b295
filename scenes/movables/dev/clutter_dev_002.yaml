# clutter_dev_002: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 2: agent_radius=0.130 movables=7 room=4.572x3.593
# feasible by reference: reference: 3 blocker(s) parked; m2 to (0.69, 0.74); m6 to (-0.21, 1.28); m1 to (-2.08, -0.58)
name: clutter_dev_002
bounds: [-2.286, -1.797, 2.286, 1.797]
robot: robots/disc_agent_r130.urdf
agent_start: [1.916, 1.208]
object: {name: target, shape: {box: [0.273, 0.273, 0.200]}, start: [1.935, -0.483]}
goal: {center: [-1.352, 0.909], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.140, 0.200]}, start: [-1.483, -0.579]}   # cylinder
  - {name: m2, shape: {cylinder: [0.113, 0.200]}, start: [0.690, -0.143]}   # cylinder
  - {name: m3, shape: {box: [0.222, 0.314, 0.200]}, start: [-1.647, -0.232]}   # box
  - {name: m4, shape: {box: [0.211, 0.248, 0.200]}, start: [-1.059, -1.003]}   # box
  - {name: m5, shape: {compound: [{box: [0.492, 0.109, 0.200], pose: [0.000, -0.192]}, {box: [0.109, 0.383, 0.200], pose: [-0.192, 0.055]}]}, start: [-1.939, -1.031]}   # ell
  - {name: m6, shape: {box: [0.397, 0.388, 0.200]}, start: [-1.450, 1.276]}   # box
  - {name: m7, shape: {compound: [{box: [0.456, 0.104, 0.200], pose: [-0.000, -0.176]}, {box: [0.104, 0.352, 0.200], pose: [0.176, 0.052]}]}, start: [-0.152, -1.135]}   # ell
