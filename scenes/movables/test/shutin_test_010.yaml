# shutin_test_010: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000014: agent_radius=0.120 kind=corner corner=0.500 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_010
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [1.250, 0.950]
object: {name: target, shape: {box: [0.283, 0.283, 0.200]}, start: [-0.370, -0.767]}
goal: {center: [-0.669, 0.419], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.590, 0.100, 0.200]}, start: [1.195, 0.650]}   # bar
  - {name: side, shape: {box: [0.100, 0.485, 0.200]}, start: [0.950, 0.947]}   # bar
