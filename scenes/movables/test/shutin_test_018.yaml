# shutin_test_018: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000028: agent_radius=0.150 kind=closet closet=0.600 door=0.380 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_018
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r150.urdf
agent_start: [1.200, 0.900]
object: {name: target, shape: {box: [0.213, 0.213, 0.200]}, start: [-0.887, -0.571]}
goal: {center: [-0.477, 0.425], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.110, 0.4]}, pose: [0.850, 1.145]}
  - {shape: {box: [0.100, 0.210, 0.4]}, pose: [0.850, 0.605]}
  - {shape: {box: [0.600, 0.100, 0.4]}, pose: [1.200, 0.550]}
movables:
  - {name: door, shape: {box: [0.100, 0.320, 0.200]}, start: [0.850, 0.900]}   # bar
