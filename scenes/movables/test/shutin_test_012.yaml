# shutin_test_012: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000017: agent_radius=0.190 kind=corner corner=0.554 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_012
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [1.223, -0.923]
object: {name: target, shape: {cylinder: [0.082, 0.200]}, start: [-0.694, 0.345]}
goal: {center: [-0.045, -0.898], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.644, 0.100, 0.200]}, start: [1.168, -0.596]}   # bar
  - {name: side, shape: {box: [0.100, 0.539, 0.200]}, start: [0.896, -0.920]}   # bar
