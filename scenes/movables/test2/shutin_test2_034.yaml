# shutin_test2_034: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000049: agent_radius=0.190 kind=closet closet=0.576 door=0.460 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_034
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [1.212, -0.912]
object: {name: target, shape: {box: [0.256, 0.256, 0.200]}, start: [-0.236, 0.712]}
goal: {center: [-0.203, -0.802], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.058, 0.4]}, pose: [0.874, -1.171]}
  - {shape: {box: [0.100, 0.158, 0.4]}, pose: [0.874, -0.603]}
  - {shape: {box: [0.576, 0.100, 0.4]}, pose: [1.212, -0.574]}
movables:
  - {name: door, shape: {box: [0.100, 0.400, 0.200]}, start: [0.874, -0.912]}   # bar
