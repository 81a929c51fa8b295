# shutin_test2_024: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000035: agent_radius=0.200 kind=corner corner=0.683 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_024
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r200.urdf
agent_start: [1.158, -0.858]
object: {name: target, shape: {box: [0.260, 0.260, 0.200]}, start: [-1.080, 0.523]}
goal: {center: [-0.267, -0.655], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.773, 0.100, 0.200]}, start: [1.103, -0.467]}   # bar
  - {name: side, shape: {box: [0.100, 0.668, 0.200]}, start: [0.767, -0.856]}   # bar
