# shutin_test_021: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000032: agent_radius=0.160 kind=closet closet=0.582 door=0.400 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_021
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.209, 0.909]
object: {name: target, shape: {box: [0.199, 0.199, 0.200]}, start: [0.006, -0.506]}
goal: {center: [0.927, 0.731], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.091, 0.4]}, pose: [-0.868, 1.154]}
  - {shape: {box: [0.100, 0.191, 0.4]}, pose: [-0.868, 0.613]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [-1.209, 0.568]}
movables:
  - {name: door, shape: {box: [0.100, 0.340, 0.200]}, start: [-0.868, 0.909]}   # bar
