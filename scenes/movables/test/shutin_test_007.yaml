# shutin_test_007: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000009: agent_radius=0.250 kind=closet closet=0.787 door=0.580 room=3.700x2.500
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_007
bounds: [-1.850, -1.250, 1.850, 1.250]
robot: robots/disc_agent_r250.urdf
agent_start: [1.456, 0.856]
object: {name: target, shape: {box: [0.271, 0.271, 0.200]}, start: [-1.015, -0.802]}
goal: {center: [-0.918, 0.944], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.104, 0.4]}, pose: [1.013, 1.198]}
  - {shape: {box: [0.100, 0.203, 0.4]}, pose: [1.013, 0.465]}
  - {shape: {box: [0.787, 0.100, 0.4]}, pose: [1.457, 0.413]}
movables:
  - {name: door, shape: {box: [0.100, 0.520, 0.200]}, start: [1.013, 0.856]}   # bar
