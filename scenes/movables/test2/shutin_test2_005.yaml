# shutin_test2_005: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000010: agent_radius=0.220 kind=closet closet=0.631 door=0.520 room=3.280x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_005
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [1.324, -0.884]
object: {name: target, shape: {cylinder: [0.123, 0.200]}, start: [-0.596, 0.765]}
goal: {center: [-0.737, -0.693], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.055, 0.4]}, pose: [0.959, -1.172]}
  - {shape: {box: [0.100, 0.156, 0.4]}, pose: [0.959, -0.547]}
  - {shape: {box: [0.631, 0.100, 0.4]}, pose: [1.325, -0.519]}
movables:
  - {name: door, shape: {box: [0.100, 0.460, 0.200]}, start: [0.959, -0.885]}   # bar
