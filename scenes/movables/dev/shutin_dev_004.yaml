# shutin_dev_004: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 6: agent_radius=0.110 kind=corner corner=0.450 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_dev_004
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r110.urdf
agent_start: [1.275, 0.975]
object: {name: target, shape: {cylinder: [0.075, 0.200]}, start: [-0.299, -0.419]}
goal: {center: [-0.308, 0.439], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.540, 0.100, 0.200]}, start: [1.220, 0.700]}   # bar
  - {name: side, shape: {box: [0.100, 0.435, 0.200]}, start: [1.000, 0.972]}   # bar
