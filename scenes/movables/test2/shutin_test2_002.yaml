# shutin_test2_002: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000002: agent_radius=0.180 kind=closet closet=0.550 door=0.440 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_002
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.225, -0.925]
object: {name: target, shape: {box: [0.195, 0.195, 0.200]}, start: [0.007, 0.856]}
goal: {center: [-0.017, -0.328], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.055, 0.4]}, pose: [-0.900, -1.172]}
  - {shape: {box: [0.100, 0.155, 0.4]}, pose: [-0.900, -0.628]}
  - {shape: {box: [0.550, 0.100, 0.4]}, pose: [-1.225, -0.600]}
movables:
  - {name: door, shape: {box: [0.100, 0.380, 0.200]}, start: [-0.900, -0.925]}   # bar
