# shutin_test_025: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000038: agent_radius=0.190 kind=closet closet=0.507 door=0.460 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_025
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [1.246, 0.946]
object: {name: target, shape: {cylinder: [0.101, 0.200]}, start: [-0.340, -0.345]}
goal: {center: [0.014, 0.856], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.023, 0.4]}, pose: [0.943, 1.188]}
  - {shape: {box: [0.100, 0.124, 0.4]}, pose: [0.943, 0.655]}
  - {shape: {box: [0.507, 0.100, 0.4]}, pose: [1.247, 0.643]}
movables:
  - {name: door, shape: {box: [0.100, 0.400, 0.200]}, start: [0.943, 0.947]}   # bar
