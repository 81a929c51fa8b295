# shutin_test_016: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000025: agent_radius=0.130 kind=closet closet=0.389 door=0.340 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_016
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.305, -1.005]
object: {name: target, shape: {box: [0.151, 0.151, 0.200]}, start: [-0.087, 0.681]}
goal: {center: [0.584, -0.676], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.024, 0.4]}, pose: [-1.061, -1.188]}
  - {shape: {box: [0.100, 0.125, 0.4]}, pose: [-1.061, -0.774]}
  - {shape: {box: [0.389, 0.100, 0.4]}, pose: [-1.305, -0.761]}
movables:
  - {name: door, shape: {box: [0.100, 0.280, 0.200]}, start: [-1.061, -1.006]}   # bar
