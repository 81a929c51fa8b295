# shutin_test_028: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000045: agent_radius=0.230 kind=corner corner=0.678 room=3.420x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_028
bounds: [-1.710, -1.200, 1.710, 1.200]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.371, -0.861]
object: {name: target, shape: {cylinder: [0.080, 0.200]}, start: [-0.100, 0.570]}
goal: {center: [0.949, -0.633], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.768, 0.100, 0.200]}, start: [-1.316, -0.472]}   # bar
  - {name: side, shape: {box: [0.100, 0.663, 0.200]}, start: [-0.982, -0.858]}   # bar
