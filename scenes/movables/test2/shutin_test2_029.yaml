# shutin_test2_029: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000044: agent_radius=0.240 kind=closet closet=0.684 door=0.560 room=3.560x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_029
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [1.438, -0.858]
object: {name: target, shape: {box: [0.182, 0.182, 0.200]}, start: [-1.209, 0.414]}
goal: {center: [-1.046, -0.702], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.062, 0.4]}, pose: [1.046, -1.169]}
  - {shape: {box: [0.100, 0.162, 0.4]}, pose: [1.046, -0.497]}
  - {shape: {box: [0.684, 0.100, 0.4]}, pose: [1.438, -0.466]}
movables:
  - {name: door, shape: {box: [0.100, 0.500, 0.200]}, start: [1.046, -0.858]}   # bar
