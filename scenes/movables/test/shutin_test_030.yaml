# shutin_test_030: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000047: agent_radius=0.240 kind=closet closet=0.612 door=0.560 room=3.560x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_030
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.474, -0.894]
object: {name: target, shape: {box: [0.252, 0.252, 0.200]}, start: [0.076, 0.509]}
goal: {center: [0.821, -0.525], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.026, 0.4]}, pose: [-1.118, -1.187]}
  - {shape: {box: [0.100, 0.126, 0.4]}, pose: [-1.118, -0.551]}
  - {shape: {box: [0.612, 0.100, 0.4]}, pose: [-1.474, -0.538]}
movables:
  - {name: door, shape: {box: [0.100, 0.500, 0.200]}, start: [-1.118, -0.894]}   # bar
