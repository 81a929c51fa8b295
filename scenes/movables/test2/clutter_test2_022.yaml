# clutter_test2_022: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000029: agent_radius=0.220 movables=13 room=4.860x2.678
# feasible by reference: reference: 6 blocker(s) parked; m7 to (0.50, -0.72); m1 to (0.46, -1.07); m2 to (1.18, 0.18); m13 to (2.02, 0.27); m9 to (2.04, 1.16); m4 to (-2.27, -1.09)
name: clutter_test2_022
bounds: [-2.430, -1.339, 2.430, 1.339]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.832, -0.084]
object: {name: target, shape: {box: [0.315, 0.315, 0.200]}, start: [-1.467, 0.916]}
goal: {center: [1.786, -0.056], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.420, 0.102, 0.200], pose: [0.000, 0.159]}, {box: [0.102, 0.318, 0.200], pose: [-0.159, -0.051]}]}, start: [1.663, -0.469]}   # ell
  - {name: m2, shape: {box: [0.387, 0.186, 0.200]}, start: [1.182, 0.261]}   # box
  - {name: m3, shape: {cylinder: [0.141, 0.200]}, start: [0.509, -0.386]}   # cylinder
  - {name: m4, shape: {cylinder: [0.133, 0.200]}, start: [1.207, 1.111]}   # cylinder
  - {name: m5, shape: {box: [0.285, 0.233, 0.200]}, start: [-1.960, -0.547]}   # box
  - {name: m6, shape: {box: [0.535, 0.084, 0.200]}, start: [0.622, 1.221]}   # bar
  - {name: m7, shape: {cylinder: [0.108, 0.200]}, start: [-0.219, 0.435]}   # cylinder
  - {name: m8, shape: {compound: [{box: [0.368, 0.118, 0.200], pose: [0.000, 0.125]}, {box: [0.118, 0.250, 0.200], pose: [-0.125, -0.059]}]}, start: [-0.071, -0.409]}   # ell
  - {name: m9, shape: {cylinder: [0.172, 0.200]}, start: [1.683, 0.997]}   # cylinder
  - {name: m10, shape: {compound: [{box: [0.476, 0.098, 0.200], pose: [0.000, 0.189]}, {box: [0.098, 0.378, 0.200], pose: [-0.189, -0.049]}]}, start: [-0.691, -0.993]}   # ell
  - {name: m11, shape: {box: [0.098, 0.457, 0.200]}, start: [2.342, 0.657]}   # bar
  - {name: m12, shape: {box: [0.427, 0.139, 0.200]}, start: [-0.751, -0.588]}   # bar
  - {name: m13, shape: {box: [0.115, 0.353, 0.200]}, start: [1.502, 0.273]}   # bar
