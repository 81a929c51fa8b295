# shutin_test_023: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000036: agent_radius=0.210 kind=corner corner=0.637 room=3.140x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_023
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.251, -0.881]
object: {name: target, shape: {cylinder: [0.144, 0.200]}, start: [0.089, 0.372]}
goal: {center: [1.238, -0.689], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.727, 0.100, 0.200]}, start: [-1.196, -0.513]}   # bar
  - {name: side, shape: {box: [0.100, 0.622, 0.200]}, start: [-0.883, -0.879]}   # bar
