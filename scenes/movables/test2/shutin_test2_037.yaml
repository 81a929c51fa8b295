# shutin_test2_037: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000054: agent_radius=0.120 kind=corner corner=0.419 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_037
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.290, -0.990]
object: {name: target, shape: {box: [0.230, 0.230, 0.200]}, start: [0.067, 0.685]}
goal: {center: [0.300, -0.721], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.509, 0.100, 0.200]}, start: [-1.235, -0.731]}   # bar
  - {name: side, shape: {box: [0.100, 0.404, 0.200]}, start: [-1.031, -0.988]}   # bar
