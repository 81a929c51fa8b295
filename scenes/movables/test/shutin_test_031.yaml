# shutin_test_031: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000048: agent_radius=0.240 kind=corner corner=0.704 room=3.560x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_031
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [1.428, 0.848]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [-1.470, -0.381]}
goal: {center: [-1.170, 0.375], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.794, 0.100, 0.200]}, start: [1.373, 0.446]}   # bar
  - {name: side, shape: {box: [0.100, 0.689, 0.200]}, start: [1.026, 0.845]}   # bar
