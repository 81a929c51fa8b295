# shutin_test2_020: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000030: agent_radius=0.120 kind=corner corner=0.486 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_020
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.257, 0.957]
object: {name: target, shape: {cylinder: [0.114, 0.200]}, start: [0.980, -0.751]}
goal: {center: [0.576, 0.318], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.576, 0.100, 0.200]}, start: [-1.202, 0.664]}   # bar
  - {name: side, shape: {box: [0.100, 0.471, 0.200]}, start: [-0.964, 0.954]}   # bar
