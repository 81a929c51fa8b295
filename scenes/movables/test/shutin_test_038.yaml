# shutin_test_038: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000057: agent_radius=0.210 kind=closet closet=0.676 door=0.500 room=3.140x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_038
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.232, 0.862]
object: {name: target, shape: {cylinder: [0.137, 0.200]}, start: [0.505, -0.672]}
goal: {center: [1.172, 0.620], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.088, 0.4]}, pose: [-0.844, 1.156]}
  - {shape: {box: [0.100, 0.188, 0.4]}, pose: [-0.844, 0.518]}
  - {shape: {box: [0.676, 0.100, 0.4]}, pose: [-1.232, 0.474]}
movables:
  - {name: door, shape: {box: [0.100, 0.440, 0.200]}, start: [-0.844, 0.862]}   # bar
