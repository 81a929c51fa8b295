# shutin_test_035: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000052: agent_radius=0.150 kind=corner corner=0.540 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_035
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r150.urdf
agent_start: [1.230, 0.930]
object: {name: target, shape: {box: [0.163, 0.163, 0.200]}, start: [-0.643, -0.833]}
goal: {center: [-0.253, 0.697], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.630, 0.100, 0.200]}, start: [1.175, 0.610]}   # bar
  - {name: side, shape: {box: [0.100, 0.525, 0.200]}, start: [0.910, 0.927]}   # bar
