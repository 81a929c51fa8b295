# shutin_test_033: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000050: agent_radius=0.230 kind=closet closet=0.679 door=0.540 room=3.420x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_033
bounds: [-1.710, -1.200, 1.710, 1.200]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.370, -0.860]
object: {name: target, shape: {cylinder: [0.123, 0.200]}, start: [-0.122, 0.715]}
goal: {center: [0.907, -0.637], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.070, 0.4]}, pose: [-0.981, -1.165]}
  - {shape: {box: [0.100, 0.169, 0.4]}, pose: [-0.981, -0.505]}
  - {shape: {box: [0.679, 0.100, 0.4]}, pose: [-1.370, -0.471]}
movables:
  - {name: door, shape: {box: [0.100, 0.480, 0.200]}, start: [-0.981, -0.860]}   # bar
