# shutin_test_026: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000042: agent_radius=0.180 kind=closet closet=0.618 door=0.440 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_026
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.191, 0.891]
object: {name: target, shape: {box: [0.271, 0.271, 0.200]}, start: [-0.682, -0.566]}
goal: {center: [-0.106, 0.456], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.089, 0.4]}, pose: [0.832, 1.156]}
  - {shape: {box: [0.100, 0.189, 0.4]}, pose: [0.832, 0.577]}
  - {shape: {box: [0.618, 0.100, 0.4]}, pose: [1.191, 0.532]}
movables:
  - {name: door, shape: {box: [0.100, 0.380, 0.200]}, start: [0.832, 0.891]}   # bar
