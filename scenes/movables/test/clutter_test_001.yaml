# clutter_test_001: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000003: agent_radius=0.100 movables=8 room=4.418x2.877
# feasible by reference: reference: 1 blocker(s) parked; m7 to (-0.01, 0.86)
name: clutter_test_001
bounds: [-2.209, -1.439, 2.209, 1.439]
robot: robots/disc_agent_r100.urdf
agent_start: [1.122, 0.027]
object: {name: target, shape: {cylinder: [0.078, 0.200]}, start: [1.472, -0.176]}
goal: {center: [-1.176, 0.833], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.771, 0.103, 0.200]}, start: [-1.395, 1.217]}   # bar
  - {name: m2, shape: {compound: [{box: [0.414, 0.104, 0.200], pose: [-0.000, -0.155]}, {box: [0.104, 0.310, 0.200], pose: [0.155, 0.052]}]}, start: [0.404, 1.204]}   # ell
  - {name: m3, shape: {cylinder: [0.139, 0.200]}, start: [1.035, 0.350]}   # cylinder
  - {name: m4, shape: {box: [0.338, 0.201, 0.200]}, start: [-1.024, -0.833]}   # box
  - {name: m5, shape: {compound: [{box: [0.422, 0.098, 0.200], pose: [-0.000, 0.162]}, {box: [0.098, 0.324, 0.200], pose: [0.162, -0.049]}]}, start: [-0.468, -1.113]}   # ell
  - {name: m6, shape: {compound: [{box: [0.431, 0.113, 0.200], pose: [-0.000, 0.159]}, {box: [0.113, 0.318, 0.200], pose: [0.159, -0.057]}]}, start: [-1.699, -0.837]}   # ell
  - {name: m7, shape: {compound: [{box: [0.467, 0.108, 0.200], pose: [0.000, -0.180]}, {box: [0.108, 0.359, 0.200], pose: [-0.180, 0.054]}]}, start: [-0.295, -0.222]}   # ell
  - {name: m8, shape: {compound: [{box: [0.436, 0.095, 0.200], pose: [0.000, 0.170]}, {box: [0.095, 0.341, 0.200], pose: [-0.170, -0.048]}]}, start: [-1.755, 0.140]}   # ell
