# shutin_test_020: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000031: agent_radius=0.170 kind=corner corner=0.503 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_020
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.248, 0.948]
object: {name: target, shape: {box: [0.181, 0.181, 0.200]}, start: [0.025, -0.761]}
goal: {center: [0.802, 0.666], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.593, 0.100, 0.200]}, start: [-1.193, 0.647]}   # bar
  - {name: side, shape: {box: [0.100, 0.488, 0.200]}, start: [-0.947, 0.946]}   # bar
