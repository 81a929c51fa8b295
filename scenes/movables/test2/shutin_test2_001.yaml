# shutin_test2_001: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000001: agent_radius=0.230 kind=closet closet=0.740 door=0.540 room=3.420x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_001
bounds: [-1.710, -1.200, 1.710, 1.200]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.340, -0.830]
object: {name: target, shape: {cylinder: [0.124, 0.200]}, start: [0.437, 0.807]}
goal: {center: [0.946, -0.312], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.100, 0.4]}, pose: [-0.920, -1.150]}
  - {shape: {box: [0.100, 0.200, 0.4]}, pose: [-0.920, -0.460]}
  - {shape: {box: [0.740, 0.100, 0.4]}, pose: [-1.340, -0.410]}
movables:
  - {name: door, shape: {box: [0.100, 0.480, 0.200]}, start: [-0.920, -0.830]}   # bar
