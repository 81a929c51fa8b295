# shutin_test2_004: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000007: agent_radius=0.210 kind=corner corner=0.599 room=3.140x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_004
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.270, 0.900]
object: {name: target, shape: {box: [0.257, 0.257, 0.200]}, start: [0.496, -0.561]}
goal: {center: [0.447, 0.878], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.689, 0.100, 0.200]}, start: [-1.215, 0.551]}   # bar
  - {name: side, shape: {box: [0.100, 0.584, 0.200]}, start: [-0.921, 0.898]}   # bar
