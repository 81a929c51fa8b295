# clutter_test2_011: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000018: agent_radius=0.160 movables=9 room=3.970x3.695
# feasible by reference: reference: 4 blocker(s) parked; m4 to (-0.09, 0.24); m6 to (-0.33, 1.12); m7 to (-0.67, 1.27); m3 to (0.18, 1.44)
name: clutter_test2_011
bounds: [-1.985, -1.848, 1.985, 1.848]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.387, 0.383]
object: {name: target, shape: {box: [0.246, 0.246, 0.200]}, start: [-1.262, -1.187]}
goal: {center: [1.453, 0.888], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.121, 0.768, 0.200]}, start: [0.512, 0.587]}   # bar
  - {name: m2, shape: {box: [0.127, 0.345, 0.200]}, start: [0.724, 1.010]}   # bar
  - {name: m3, shape: {compound: [{box: [0.418, 0.106, 0.200], pose: [-0.000, -0.156]}, {box: [0.106, 0.312, 0.200], pose: [0.156, 0.053]}]}, start: [0.424, -1.403]}   # ell
  - {name: m4, shape: {compound: [{box: [0.363, 0.105, 0.200], pose: [0.000, -0.129]}, {box: [0.105, 0.258, 0.200], pose: [-0.129, 0.053]}]}, start: [-0.207, -0.999]}   # ell
  - {name: m5, shape: {compound: [{box: [0.475, 0.103, 0.200], pose: [-0.000, -0.186]}, {box: [0.103, 0.372, 0.200], pose: [0.186, 0.052]}]}, start: [-0.517, 0.781]}   # ell
  - {name: m6, shape: {compound: [{box: [0.421, 0.098, 0.200], pose: [0.000, 0.161]}, {box: [0.098, 0.323, 0.200], pose: [-0.161, -0.049]}]}, start: [1.306, 0.363]}   # ell
  - {name: m7, shape: {box: [0.160, 0.299, 0.200]}, start: [1.015, -1.009]}   # box
  - {name: m8, shape: {compound: [{box: [0.304, 0.084, 0.200], pose: [-0.000, 0.110]}, {box: [0.084, 0.220, 0.200], pose: [0.110, -0.042]}]}, start: [-1.648, 1.352]}   # ell
  - {name: m9, shape: {box: [0.399, 0.288, 0.200]}, start: [-1.156, 1.478]}   # box
