# shutin_test_040: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000059: agent_radius=0.140 kind=corner corner=0.476 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_040
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.262, 0.962]
object: {name: target, shape: {cylinder: [0.109, 0.200]}, start: [0.085, -0.730]}
goal: {center: [-0.241, 0.786], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.566, 0.100, 0.200]}, start: [1.207, 0.674]}   # bar
  - {name: side, shape: {box: [0.100, 0.461, 0.200]}, start: [0.974, 0.959]}   # bar
