# clutter_test2_023: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000031: agent_radius=0.190 movables=9 room=3.228x2.986
# feasible by reference: reference: 3 blocker(s) parked; m6 to (-0.67, -1.25); m7 to (-0.04, -0.91); m5 to (1.11, -0.62)
name: clutter_test2_023
bounds: [-1.614, -1.493, 1.614, 1.493]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.074, -0.143]
object: {name: target, shape: {box: [0.214, 0.214, 0.200]}, start: [-1.034, 0.841]}
goal: {center: [1.137, 0.814], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.345, 0.244, 0.200]}, start: [0.374, -0.969]}   # box
  - {name: m2, shape: {compound: [{box: [0.328, 0.114, 0.200], pose: [-0.000, -0.107]}, {box: [0.114, 0.214, 0.200], pose: [0.107, 0.057]}]}, start: [0.084, 0.078]}   # ell
  - {name: m3, shape: {box: [0.257, 0.394, 0.200]}, start: [1.364, 1.057]}   # box
  - {name: m4, shape: {cylinder: [0.138, 0.200]}, start: [0.345, -0.273]}   # cylinder
  - {name: m5, shape: {box: [0.091, 0.353, 0.200]}, start: [0.671, 1.021]}   # bar
  - {name: m6, shape: {box: [0.424, 0.137, 0.200]}, start: [-0.666, 0.513]}   # bar
  - {name: m7, shape: {compound: [{box: [0.385, 0.119, 0.200], pose: [0.000, -0.133]}, {box: [0.119, 0.266, 0.200], pose: [-0.133, 0.060]}]}, start: [0.839, 0.412]}   # ell
  - {name: m8, shape: {box: [0.380, 0.273, 0.200]}, start: [0.074, 1.275]}   # box
  - {name: m9, shape: {box: [0.384, 0.167, 0.200]}, start: [0.797, -0.276]}   # box
