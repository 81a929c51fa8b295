# shutin_test2_033: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000048: agent_radius=0.110 kind=closet closet=0.359 door=0.300 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_033
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r110.urdf
agent_start: [1.320, -1.020]
object: {name: target, shape: {box: [0.237, 0.237, 0.200]}, start: [-0.345, 0.395]}
goal: {center: [-0.663, -0.843], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.030, 0.4]}, pose: [1.091, -1.185]}
  - {shape: {box: [0.100, 0.129, 0.4]}, pose: [1.091, -0.806]}
  - {shape: {box: [0.359, 0.100, 0.4]}, pose: [1.321, -0.791]}
movables:
  - {name: door, shape: {box: [0.100, 0.240, 0.200]}, start: [1.091, -1.020]}   # bar
