# shutin_test_027: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000044: agent_radius=0.150 kind=closet closet=0.580 door=0.380 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_027
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.210, -0.910]
object: {name: target, shape: {cylinder: [0.085, 0.200]}, start: [1.063, 0.451]}
goal: {center: [0.524, -0.332], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.100, 0.4]}, pose: [-0.870, -1.150]}
  - {shape: {box: [0.100, 0.200, 0.4]}, pose: [-0.870, -0.620]}
  - {shape: {box: [0.580, 0.100, 0.4]}, pose: [-1.210, -0.570]}
movables:
  - {name: door, shape: {box: [0.100, 0.320, 0.200]}, start: [-0.870, -0.910]}   # bar
