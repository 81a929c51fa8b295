# shutin_test_034: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000051: agent_radius=0.240 kind=closet closet=0.754 door=0.560 room=3.560x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_034
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [1.403, -0.823]
object: {name: target, shape: {box: [0.179, 0.179, 0.200]}, start: [-1.383, 0.694]}
goal: {center: [-0.649, -0.313], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.097, 0.4]}, pose: [0.976, -1.152]}
  - {shape: {box: [0.100, 0.197, 0.4]}, pose: [0.976, -0.444]}
  - {shape: {box: [0.754, 0.100, 0.4]}, pose: [1.403, -0.396]}
movables:
  - {name: door, shape: {box: [0.100, 0.500, 0.200]}, start: [0.976, -0.823]}   # bar
