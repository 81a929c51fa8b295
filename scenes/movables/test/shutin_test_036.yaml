# shutin_test_036: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000053: agent_radius=0.150 kind=closet closet=0.581 door=0.380 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_036
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.209, 0.909]
object: {name: target, shape: {cylinder: [0.090, 0.200]}, start: [0.522, -0.301]}
goal: {center: [0.853, 0.311], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.100, 0.4]}, pose: [-0.869, 1.150]}
  - {shape: {box: [0.100, 0.201, 0.4]}, pose: [-0.869, 0.619]}
  - {shape: {box: [0.581, 0.100, 0.4]}, pose: [-1.210, 0.569]}
movables:
  - {name: door, shape: {box: [0.100, 0.320, 0.200]}, start: [-0.869, 0.910]}   # bar
