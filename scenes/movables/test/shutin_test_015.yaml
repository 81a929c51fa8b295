# shutin_test_015: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000023: agent_radius=0.160 kind=closet closet=0.568 door=0.400 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_015
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.216, -0.916]
object: {name: target, shape: {cylinder: [0.119, 0.200]}, start: [0.681, 0.739]}
goal: {center: [0.684, -0.786], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.084, 0.4]}, pose: [-0.882, -1.158]}
  - {shape: {box: [0.100, 0.184, 0.4]}, pose: [-0.882, -0.624]}
  - {shape: {box: [0.568, 0.100, 0.4]}, pose: [-1.216, -0.582]}
movables:
  - {name: door, shape: {box: [0.100, 0.340, 0.200]}, start: [-0.882, -0.916]}   # bar
