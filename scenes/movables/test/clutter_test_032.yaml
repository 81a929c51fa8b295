# clutter_test_032: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000044: agent_radius=0.230 movables=7 room=3.894x3.794
# feasible by reference: reference: 1 blocker(s) parked; m1 to (1.09, 1.57)
name: clutter_test_032
bounds: [-1.947, -1.897, 1.947, 1.897]
robot: robots/disc_agent_r230.urdf
agent_start: [1.270, -0.173]
object: {name: target, shape: {cylinder: [0.130, 0.200]}, start: [1.376, -0.867]}
goal: {center: [-1.222, 1.232], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.400, 0.088, 0.200], pose: [0.000, -0.156]}, {box: [0.088, 0.312, 0.200], pose: [-0.156, 0.044]}]}, start: [-0.593, -0.153]}   # ell
  - {name: m2, shape: {compound: [{box: [0.436, 0.098, 0.200], pose: [-0.000, 0.169]}, {box: [0.098, 0.338, 0.200], pose: [0.169, -0.049]}]}, start: [-0.212, 1.409]}   # ell
  - {name: m3, shape: {box: [0.393, 0.362, 0.200]}, start: [0.270, 1.705]}   # box
  - {name: m4, shape: {cylinder: [0.120, 0.200]}, start: [-0.533, 0.407]}   # cylinder
  - {name: m5, shape: {compound: [{box: [0.328, 0.102, 0.200], pose: [-0.000, -0.113]}, {box: [0.102, 0.226, 0.200], pose: [0.113, 0.051]}]}, start: [1.765, 0.963]}   # ell
  - {name: m6, shape: {box: [0.721, 0.105, 0.200]}, start: [0.319, 0.855]}   # bar
  - {name: m7, shape: {box: [0.096, 0.420, 0.200]}, start: [0.782, 1.597]}   # bar
