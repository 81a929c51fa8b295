# shutin_test2_017: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000026: agent_radius=0.210 kind=corner corner=0.623 room=3.140x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_017
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [1.258, 0.888]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [-0.354, -0.340]}
goal: {center: [-1.137, 0.864], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.713, 0.100, 0.200]}, start: [1.203, 0.527]}   # bar
  - {name: side, shape: {box: [0.100, 0.608, 0.200]}, start: [0.897, 0.886]}   # bar
