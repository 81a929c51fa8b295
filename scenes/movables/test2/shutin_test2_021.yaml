# shutin_test2_021: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000032: agent_radius=0.110 kind=corner corner=0.413 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_021
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.293, 0.993]
object: {name: target, shape: {cylinder: [0.124, 0.200]}, start: [0.295, -0.619]}
goal: {center: [0.474, 0.679], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.503, 0.100, 0.200]}, start: [-1.238, 0.737]}   # bar
  - {name: side, shape: {box: [0.100, 0.398, 0.200]}, start: [-1.037, 0.991]}   # bar
