# shutin_test_005: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000007: agent_radius=0.100 kind=closet closet=0.485 door=0.280 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_005
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [1.257, -0.957]
object: {name: target, shape: {cylinder: [0.121, 0.200]}, start: [-0.676, 0.727]}
goal: {center: [-0.701, -0.574], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.102, 0.4]}, pose: [0.965, -1.149]}
  - {shape: {box: [0.100, 0.203, 0.4]}, pose: [0.965, -0.716]}
  - {shape: {box: [0.485, 0.100, 0.4]}, pose: [1.258, -0.665]}
movables:
  - {name: door, shape: {box: [0.100, 0.220, 0.200]}, start: [0.965, -0.958]}   # bar
