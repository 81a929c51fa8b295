# shutin_test2_036: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000052: agent_radius=0.110 kind=closet closet=0.384 door=0.300 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_036
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r110.urdf
agent_start: [1.308, -1.008]
object: {name: target, shape: {cylinder: [0.083, 0.200]}, start: [-0.899, 0.886]}
goal: {center: [0.213, -0.705], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.042, 0.4]}, pose: [1.066, -1.179]}
  - {shape: {box: [0.100, 0.142, 0.4]}, pose: [1.066, -0.787]}
  - {shape: {box: [0.384, 0.100, 0.4]}, pose: [1.308, -0.766]}
movables:
  - {name: door, shape: {box: [0.100, 0.240, 0.200]}, start: [1.066, -1.008]}   # bar
