# shutin_test_006: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000008: agent_radius=0.160 kind=corner corner=0.519 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_006
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [1.240, 0.940]
object: {name: target, shape: {cylinder: [0.082, 0.200]}, start: [-0.355, -0.357]}
goal: {center: [-0.583, 0.367], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.609, 0.100, 0.200]}, start: [1.185, 0.631]}   # bar
  - {name: side, shape: {box: [0.100, 0.504, 0.200]}, start: [0.931, 0.938]}   # bar
