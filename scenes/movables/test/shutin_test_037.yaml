# shutin_test_037: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000056: agent_radius=0.140 kind=corner corner=0.483 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_037
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.258, 0.958]
object: {name: target, shape: {box: [0.241, 0.241, 0.200]}, start: [-0.616, -0.730]}
goal: {center: [0.086, 0.335], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.573, 0.100, 0.200]}, start: [1.203, 0.667]}   # bar
  - {name: side, shape: {box: [0.100, 0.468, 0.200]}, start: [0.967, 0.956]}   # bar
