# shutin_test_001: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000001: agent_radius=0.140 kind=closet closet=0.538 door=0.360 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_001
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.231, 0.931]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [-0.867, -0.529]}
goal: {center: [-0.229, 0.465], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.089, 0.4]}, pose: [0.912, 1.156]}
  - {shape: {box: [0.100, 0.189, 0.4]}, pose: [0.912, 0.657]}
  - {shape: {box: [0.538, 0.100, 0.4]}, pose: [1.231, 0.612]}
movables:
  - {name: door, shape: {box: [0.100, 0.300, 0.200]}, start: [0.912, 0.931]}   # bar
