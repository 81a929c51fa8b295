# shutin_test2_023: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000034: agent_radius=0.180 kind=closet closet=0.608 door=0.440 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_023
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.196, -0.896]
object: {name: target, shape: {cylinder: [0.101, 0.200]}, start: [-0.158, 0.885]}
goal: {center: [-0.065, -0.611], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.084, 0.4]}, pose: [0.842, -1.158]}
  - {shape: {box: [0.100, 0.184, 0.4]}, pose: [0.842, -0.584]}
  - {shape: {box: [0.608, 0.100, 0.4]}, pose: [1.196, -0.542]}
movables:
  - {name: door, shape: {box: [0.100, 0.380, 0.200]}, start: [0.842, -0.896]}   # bar
