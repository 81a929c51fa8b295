# clutter_test2_028: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000037: agent_radius=0.140 movables=5 room=3.662x2.614
# feasible by reference: reference: 1 blocker(s) parked; m5 to (-0.18, -0.16)
name: clutter_test2_028
bounds: [-1.831, -1.307, 1.831, 1.307]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.264, 0.009]
object: {name: target, shape: {box: [0.170, 0.170, 0.200]}, start: [-1.569, 0.576]}
goal: {center: [1.003, 0.774], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.162, 0.260, 0.200]}, start: [0.271, -0.744]}   # box
  - {name: m2, shape: {compound: [{box: [0.469, 0.091, 0.200], pose: [0.000, -0.189]}, {box: [0.091, 0.378, 0.200], pose: [-0.189, 0.046]}]}, start: [-1.056, -0.847]}   # ell
  - {name: m3, shape: {box: [0.113, 0.518, 0.200]}, start: [1.327, -0.587]}   # bar
  - {name: m4, shape: {box: [0.254, 0.227, 0.200]}, start: [1.226, -0.056]}   # box
  - {name: m5, shape: {cylinder: [0.095, 0.200]}, start: [-0.184, 0.561]}   # cylinder
