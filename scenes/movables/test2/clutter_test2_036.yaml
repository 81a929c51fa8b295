# clutter_test2_036: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000046: agent_radius=0.140 movables=16 room=3.676x2.584
# feasible by reference: reference: 4 blocker(s) parked; m15 to (1.70, -0.91); m11 to (-0.14, -0.05); m2 to (-0.49, 0.70); m12 to (-0.57, -0.30)
name: clutter_test2_036
bounds: [-1.838, -1.292, 1.838, 1.292]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.278, -0.384]
object: {name: target, shape: {box: [0.152, 0.152, 0.200]}, start: [-1.128, 0.509]}
goal: {center: [1.120, 0.558], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.112, 0.782, 0.200]}, start: [1.472, 0.220]}   # bar
  - {name: m2, shape: {box: [0.549, 0.144, 0.200]}, start: [-0.571, 0.542]}   # bar
  - {name: m3, shape: {compound: [{box: [0.449, 0.111, 0.200], pose: [0.000, -0.169]}, {box: [0.111, 0.338, 0.200], pose: [-0.169, 0.056]}]}, start: [-1.054, 0.964]}   # ell
  - {name: m4, shape: {cylinder: [0.118, 0.200]}, start: [1.245, -0.655]}   # cylinder
  - {name: m5, shape: {box: [0.192, 0.208, 0.200]}, start: [-0.310, 1.027]}   # box
  - {name: m6, shape: {box: [0.269, 0.263, 0.200]}, start: [0.196, -0.354]}   # box
  - {name: m7, shape: {box: [0.377, 0.399, 0.200]}, start: [0.721, -1.009]}   # box
  - {name: m8, shape: {cylinder: [0.131, 0.200]}, start: [-1.684, 0.284]}   # cylinder
  - {name: m9, shape: {cylinder: [0.113, 0.200]}, start: [-1.152, -0.905]}   # cylinder
  - {name: m10, shape: {cylinder: [0.173, 0.200]}, start: [-0.425, -1.109]}   # cylinder
  - {name: m11, shape: {box: [0.316, 0.321, 0.200]}, start: [-0.055, 0.074]}   # box
  - {name: m12, shape: {box: [0.784, 0.100, 0.200]}, start: [-0.811, 0.139]}   # bar
  - {name: m13, shape: {cylinder: [0.149, 0.200]}, start: [-1.634, -0.339]}   # cylinder
  - {name: m14, shape: {box: [0.302, 0.250, 0.200]}, start: [0.338, -1.084]}   # box
  - {name: m15, shape: {cylinder: [0.136, 0.200]}, start: [1.016, 0.569]}   # cylinder
  - {name: m16, shape: {cylinder: [0.192, 0.200]}, start: [0.567, -0.188]}   # cylinder
