# clutter_test_029: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000040: agent_radius=0.170 movables=5 room=3.403x3.287
# feasible by reference: reference: 2 blocker(s) parked; m1 to (-0.76, -1.04); m2 to (0.43, 1.20)
name: clutter_test_029
bounds: [-1.702, -1.644, 1.702, 1.644]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.364, 1.050]
object: {name: target, shape: {box: [0.221, 0.221, 0.200]}, start: [-1.088, -0.466]}
goal: {center: [1.294, -0.087], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.120, 0.795, 0.200]}, start: [-0.761, -0.397]}   # bar
  - {name: m2, shape: {box: [0.112, 0.536, 0.200]}, start: [1.269, 0.361]}   # bar
  - {name: m3, shape: {box: [0.137, 0.611, 0.200]}, start: [-1.392, -0.745]}   # bar
  - {name: m4, shape: {compound: [{box: [0.448, 0.110, 0.200], pose: [0.000, -0.169]}, {box: [0.110, 0.338, 0.200], pose: [-0.169, 0.055]}]}, start: [0.787, 1.281]}   # ell
  - {name: m5, shape: {box: [0.591, 0.098, 0.200]}, start: [1.295, -0.994]}   # bar
