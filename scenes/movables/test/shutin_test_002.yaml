# shutin_test_002: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000002: agent_radius=0.140 kind=corner corner=0.539 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_002
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.230, -0.930]
object: {name: target, shape: {box: [0.254, 0.254, 0.200]}, start: [-0.641, 0.892]}
goal: {center: [-0.136, -0.383], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.629, 0.100, 0.200]}, start: [1.175, -0.611]}   # bar
  - {name: side, shape: {box: [0.100, 0.524, 0.200]}, start: [0.911, -0.928]}   # bar
