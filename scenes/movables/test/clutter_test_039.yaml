# clutter_test_039: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000052: agent_radius=0.130 movables=15 room=3.911x2.594
# feasible by reference: reference: 6 blocker(s) parked; m12 to (-1.74, 0.92); m6 to (-0.85, 0.97); m8 to (1.19, 1.23); m1 to (-0.23, 0.93); m13 to (1.84, -0.55); m10 to (0.55, 0.30)
name: clutter_test_039
bounds: [-1.956, -1.297, 1.956, 1.297]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.102, -0.685]
object: {name: target, shape: {cylinder: [0.175, 0.200]}, start: [-1.331, -0.090]}
goal: {center: [1.078, 0.305], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.338, 0.113, 0.200], pose: [-0.000, -0.113]}, {box: [0.113, 0.225, 0.200], pose: [0.113, 0.057]}]}, start: [0.453, -0.230]}   # ell
  - {name: m2, shape: {box: [0.343, 0.260, 0.200]}, start: [-0.585, 0.521]}   # box
  - {name: m3, shape: {compound: [{box: [0.447, 0.106, 0.200], pose: [0.000, 0.171]}, {box: [0.106, 0.341, 0.200], pose: [-0.171, -0.053]}]}, start: [-1.260, 0.658]}   # ell
  - {name: m4, shape: {box: [0.198, 0.371, 0.200]}, start: [1.600, -1.099]}   # box
  - {name: m5, shape: {box: [0.346, 0.310, 0.200]}, start: [1.537, -0.173]}   # box
  - {name: m6, shape: {box: [0.198, 0.185, 0.200]}, start: [-0.169, -0.587]}   # box
  - {name: m7, shape: {box: [0.179, 0.395, 0.200]}, start: [1.674, 1.098]}   # box
  - {name: m8, shape: {box: [0.497, 0.108, 0.200]}, start: [-0.127, -0.053]}   # bar
  - {name: m9, shape: {box: [0.127, 0.698, 0.200]}, start: [0.354, 0.848]}   # bar
  - {name: m10, shape: {box: [0.373, 0.302, 0.200]}, start: [0.710, 0.335]}   # box
  - {name: m11, shape: {cylinder: [0.172, 0.200]}, start: [1.193, -0.953]}   # cylinder
  - {name: m12, shape: {cylinder: [0.119, 0.200]}, start: [-0.776, -0.039]}   # cylinder
  - {name: m13, shape: {box: [0.195, 0.350, 0.200]}, start: [-0.597, -0.634]}   # box
  - {name: m14, shape: {box: [0.160, 0.268, 0.200]}, start: [-0.319, 1.136]}   # box
  - {name: m15, shape: {box: [0.712, 0.093, 0.200]}, start: [0.391, -1.042]}   # bar
