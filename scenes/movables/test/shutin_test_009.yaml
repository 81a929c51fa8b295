# shutin_test_009: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000013: agent_radius=0.220 kind=corner corner=0.677 room=3.280x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_009
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.301, 0.861]
object: {name: target, shape: {cylinder: [0.091, 0.200]}, start: [1.258, -0.458]}
goal: {center: [0.068, 0.385], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.767, 0.100, 0.200]}, start: [-1.246, 0.473]}   # bar
  - {name: side, shape: {box: [0.100, 0.662, 0.200]}, start: [-0.913, 0.859]}   # bar
