# shutin_test_003: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000003: agent_radius=0.240 kind=corner corner=0.646 room=3.560x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_003
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.457, 0.877]
object: {name: target, shape: {cylinder: [0.141, 0.200]}, start: [-0.020, -0.415]}
goal: {center: [0.391, 0.848], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.736, 0.100, 0.200]}, start: [-1.402, 0.504]}   # bar
  - {name: side, shape: {box: [0.100, 0.631, 0.200]}, start: [-1.084, 0.874]}   # bar
