# shutin_test_014: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000021: agent_radius=0.240 kind=corner corner=0.698 room=3.560x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_014
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.431, 0.851]
object: {name: target, shape: {cylinder: [0.111, 0.200]}, start: [0.910, -0.597]}
goal: {center: [0.438, 0.680], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.788, 0.100, 0.200]}, start: [-1.376, 0.452]}   # bar
  - {name: side, shape: {box: [0.100, 0.683, 0.200]}, start: [-1.032, 0.848]}   # bar
