# clutter_test2_026: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000035: agent_radius=0.230 movables=12 room=3.849x2.904
# feasible by reference: reference: 3 blocker(s) parked; m9 to (1.69, 0.53); m3 to (-0.15, 0.65); m6 to (-1.65, -0.40)
name: clutter_test2_026
bounds: [-1.925, -1.452, 1.925, 1.452]
robot: robots/disc_agent_r230.urdf
agent_start: [1.140, 0.968]
object: {name: target, shape: {cylinder: [0.168, 0.200]}, start: [1.303, -0.219]}
goal: {center: [-1.301, -0.940], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.330, 0.106, 0.200], pose: [0.000, -0.112]}, {box: [0.106, 0.224, 0.200], pose: [-0.112, 0.053]}]}, start: [0.094, -0.828]}   # ell
  - {name: m2, shape: {compound: [{box: [0.379, 0.105, 0.200], pose: [-0.000, 0.137]}, {box: [0.105, 0.274, 0.200], pose: [0.137, -0.053]}]}, start: [1.159, -0.848]}   # ell
  - {name: m3, shape: {compound: [{box: [0.387, 0.082, 0.200], pose: [0.000, -0.153]}, {box: [0.082, 0.305, 0.200], pose: [-0.153, 0.041]}]}, start: [-0.152, 0.128]}   # ell
  - {name: m4, shape: {cylinder: [0.150, 0.200]}, start: [0.572, -1.170]}   # cylinder
  - {name: m5, shape: {cylinder: [0.180, 0.200]}, start: [-0.609, 1.003]}   # cylinder
  - {name: m6, shape: {compound: [{box: [0.476, 0.118, 0.200], pose: [0.000, -0.179]}, {box: [0.118, 0.358, 0.200], pose: [-0.179, 0.059]}]}, start: [-1.209, 0.122]}   # ell
  - {name: m7, shape: {box: [0.305, 0.385, 0.200]}, start: [-1.234, 0.877]}   # box
  - {name: m8, shape: {box: [0.224, 0.192, 0.200]}, start: [-1.680, -1.355]}   # box
  - {name: m9, shape: {compound: [{box: [0.336, 0.090, 0.200], pose: [0.000, -0.123]}, {box: [0.090, 0.246, 0.200], pose: [-0.123, 0.045]}]}, start: [1.486, 0.410]}   # ell
  - {name: m10, shape: {box: [0.598, 0.121, 0.200]}, start: [-0.391, -0.542]}   # bar
  - {name: m11, shape: {compound: [{box: [0.366, 0.085, 0.200], pose: [0.000, -0.141]}, {box: [0.085, 0.281, 0.200], pose: [-0.141, 0.043]}]}, start: [1.735, -1.178]}   # ell
  - {name: m12, shape: {box: [0.105, 0.526, 0.200]}, start: [-0.346, -1.049]}   # bar
