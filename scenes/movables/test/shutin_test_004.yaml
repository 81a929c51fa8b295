# shutin_test_004: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000006: agent_radius=0.130 kind=corner corner=0.374 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_004
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r130.urdf
agent_start: [1.313, -1.013]
object: {name: target, shape: {box: [0.250, 0.250, 0.200]}, start: [-0.390, 0.434]}
goal: {center: [-0.746, -0.385], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.464, 0.100, 0.200]}, start: [1.258, -0.776]}   # bar
  - {name: side, shape: {box: [0.100, 0.359, 0.200]}, start: [1.076, -1.010]}   # bar
