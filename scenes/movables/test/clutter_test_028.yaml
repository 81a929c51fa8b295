# clutter_test_028: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000039: agent_radius=0.180 movables=5 room=3.265x3.281
# feasible by reference: reference: 0 blocker(s) parked
name: clutter_test_028
bounds: [-1.633, -1.641, 1.633, 1.641]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.164, -0.299]
object: {name: target, shape: {box: [0.300, 0.300, 0.200]}, start: [-1.287, -0.816]}
goal: {center: [1.118, -1.110], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.491, 0.144, 0.200]}, start: [-0.431, 1.568]}   # bar
  - {name: m2, shape: {box: [0.337, 0.129, 0.200]}, start: [1.190, -1.572]}   # bar
  - {name: m3, shape: {box: [0.211, 0.304, 0.200]}, start: [-0.689, 0.151]}   # box
  - {name: m4, shape: {compound: [{box: [0.361, 0.106, 0.200], pose: [-0.000, 0.128]}, {box: [0.106, 0.255, 0.200], pose: [0.128, -0.053]}]}, start: [-0.956, 1.189]}   # ell
  - {name: m5, shape: {box: [0.527, 0.090, 0.200]}, start: [-0.098, 0.298]}   # bar
