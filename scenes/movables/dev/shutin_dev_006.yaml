# shutin_dev_006: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 8: agent_radius=0.180 kind=corner corner=0.500 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_dev_006
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.250, 0.950]
object: {name: target, shape: {box: [0.213, 0.213, 0.200]}, start: [-0.983, -0.680]}
goal: {center: [-0.092, 0.644], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.590, 0.100, 0.200]}, start: [1.195, 0.650]}   # bar
  - {name: side, shape: {box: [0.100, 0.485, 0.200]}, start: [0.950, 0.947]}   # bar
