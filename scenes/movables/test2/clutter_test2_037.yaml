# clutter_test2_037: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000048: agent_radius=0.160 movables=17 room=3.488x3.657
# feasible by reference: reference: 3 blocker(s) parked; m5 to (-0.78, -0.92); m16 to (-1.17, -1.26); m2 to (0.01, -0.64)
name: clutter_test2_037
bounds: [-1.744, -1.829, 1.744, 1.829]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.032, 0.147]
object: {name: target, shape: {box: [0.284, 0.284, 0.200]}, start: [-1.146, 0.844]}
goal: {center: [1.175, 0.304], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.312, 0.130, 0.200]}, start: [-0.525, -1.443]}   # bar
  - {name: m2, shape: {compound: [{box: [0.419, 0.118, 0.200], pose: [0.000, 0.151]}, {box: [0.118, 0.301, 0.200], pose: [-0.151, -0.059]}]}, start: [0.206, 0.999]}   # ell
  - {name: m3, shape: {box: [0.139, 0.472, 0.200]}, start: [-0.229, 1.534]}   # bar
  - {name: m4, shape: {box: [0.337, 0.080, 0.200]}, start: [-0.358, 0.046]}   # bar
  - {name: m5, shape: {compound: [{box: [0.389, 0.110, 0.200], pose: [-0.000, -0.140]}, {box: [0.110, 0.279, 0.200], pose: [0.140, 0.055]}]}, start: [-0.423, 0.439]}   # ell
  - {name: m6, shape: {box: [0.327, 0.095, 0.200]}, start: [0.189, -1.209]}   # bar
  - {name: m7, shape: {cylinder: [0.185, 0.200]}, start: [1.441, 1.292]}   # cylinder
  - {name: m8, shape: {compound: [{box: [0.420, 0.104, 0.200], pose: [0.000, 0.158]}, {box: [0.104, 0.316, 0.200], pose: [-0.158, -0.052]}]}, start: [-0.894, 1.527]}   # ell
  - {name: m9, shape: {box: [0.213, 0.250, 0.200]}, start: [0.090, -0.885]}   # box
  - {name: m10, shape: {box: [0.123, 0.533, 0.200]}, start: [0.075, 1.532]}   # bar
  - {name: m11, shape: {compound: [{box: [0.463, 0.116, 0.200], pose: [-0.000, -0.174]}, {box: [0.116, 0.347, 0.200], pose: [0.174, 0.058]}]}, start: [1.032, -1.388]}   # ell
  - {name: m12, shape: {cylinder: [0.137, 0.200]}, start: [0.561, 0.200]}   # cylinder
  - {name: m13, shape: {box: [0.173, 0.269, 0.200]}, start: [0.604, 1.611]}   # box
  - {name: m14, shape: {compound: [{box: [0.459, 0.103, 0.200], pose: [-0.000, 0.178]}, {box: [0.103, 0.356, 0.200], pose: [0.178, -0.052]}]}, start: [0.491, -0.825]}   # ell
  - {name: m15, shape: {cylinder: [0.186, 0.200]}, start: [0.885, -0.244]}   # cylinder
  - {name: m16, shape: {cylinder: [0.197, 0.200]}, start: [0.067, 0.423]}   # cylinder
  - {name: m17, shape: {box: [0.084, 0.538, 0.200]}, start: [-1.675, -0.185]}   # bar
