# clutter_test2_027: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000036: agent_radius=0.140 movables=5 room=4.791x3.033
# feasible by reference: reference: 2 blocker(s) parked; m2 to (0.94, 1.16); m3 to (-0.44, 0.73)
name: clutter_test2_027
bounds: [-2.396, -1.517, 2.396, 1.517]
robot: robots/disc_agent_r140.urdf
agent_start: [1.817, 0.061]
object: {name: target, shape: {cylinder: [0.107, 0.200]}, start: [1.848, -0.573]}
goal: {center: [-1.446, 0.642], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.358, 0.105, 0.200], pose: [-0.000, -0.127]}, {box: [0.105, 0.253, 0.200], pose: [0.127, 0.053]}]}, start: [-2.031, 0.081]}   # ell
  - {name: m2, shape: {box: [0.129, 0.671, 0.200]}, start: [0.979, -0.919]}   # bar
  - {name: m3, shape: {box: [0.125, 0.401, 0.200]}, start: [-1.439, 0.254]}   # bar
  - {name: m4, shape: {box: [0.355, 0.156, 0.200]}, start: [2.053, 0.903]}   # box
  - {name: m5, shape: {box: [0.566, 0.128, 0.200]}, start: [-0.660, 0.054]}   # bar
