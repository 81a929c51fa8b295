# shutin_test_011: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000016: agent_radius=0.180 kind=closet closet=0.498 door=0.440 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_011
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.251, -0.951]
object: {name: target, shape: {box: [0.205, 0.205, 0.200]}, start: [0.743, 0.309]}
goal: {center: [0.655, -0.865], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.029, 0.4]}, pose: [-0.952, -1.186]}
  - {shape: {box: [0.100, 0.129, 0.4]}, pose: [-0.952, -0.667]}
  - {shape: {box: [0.498, 0.100, 0.4]}, pose: [-1.251, -0.652]}
movables:
  - {name: door, shape: {box: [0.100, 0.380, 0.200]}, start: [-0.952, -0.951]}   # bar
