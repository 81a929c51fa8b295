# shutin_test_013: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000018: agent_radius=0.220 kind=corner corner=0.548 room=3.280x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_013
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [1.366, 0.926]
object: {name: target, shape: {box: [0.241, 0.241, 0.200]}, start: [-0.877, -0.652]}
goal: {center: [-0.677, 0.528], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.638, 0.100, 0.200]}, start: [1.311, 0.602]}   # bar
  - {name: side, shape: {box: [0.100, 0.533, 0.200]}, start: [1.042, 0.923]}   # bar
