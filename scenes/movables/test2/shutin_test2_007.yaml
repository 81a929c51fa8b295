# shutin_test2_007: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000012: agent_radius=0.120 kind=closet closet=0.469 door=0.320 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_007
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.265, -0.965]
object: {name: target, shape: {box: [0.182, 0.182, 0.200]}, start: [0.271, 0.610]}
goal: {center: [1.084, -0.750], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.074, 0.4]}, pose: [-0.981, -1.163]}
  - {shape: {box: [0.100, 0.175, 0.4]}, pose: [-0.981, -0.718]}
  - {shape: {box: [0.469, 0.100, 0.4]}, pose: [-1.266, -0.681]}
movables:
  - {name: door, shape: {box: [0.100, 0.260, 0.200]}, start: [-0.981, -0.966]}   # bar
