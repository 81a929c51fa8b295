# shutin_test2_013: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000020: agent_radius=0.170 kind=closet closet=0.612 door=0.420 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_013
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.194, 0.894]
object: {name: target, shape: {box: [0.221, 0.221, 0.200]}, start: [0.116, -0.646]}
goal: {center: [0.192, 0.537], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.096, 0.4]}, pose: [-0.838, 1.152]}
  - {shape: {box: [0.100, 0.196, 0.4]}, pose: [-0.838, 0.586]}
  - {shape: {box: [0.612, 0.100, 0.4]}, pose: [-1.194, 0.538]}
movables:
  - {name: door, shape: {box: [0.100, 0.360, 0.200]}, start: [-0.838, 0.894]}   # bar
