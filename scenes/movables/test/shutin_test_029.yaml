# shutin_test_029: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000046: agent_radius=0.190 kind=closet closet=0.621 door=0.460 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_029
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.189, 0.889]
object: {name: target, shape: {box: [0.152, 0.152, 0.200]}, start: [0.809, -0.357]}
goal: {center: [0.660, 0.451], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.080, 0.4]}, pose: [-0.829, 1.160]}
  - {shape: {box: [0.100, 0.181, 0.4]}, pose: [-0.829, 0.569]}
  - {shape: {box: [0.621, 0.100, 0.4]}, pose: [-1.190, 0.529]}
movables:
  - {name: door, shape: {box: [0.100, 0.400, 0.200]}, start: [-0.829, 0.890]}   # bar
