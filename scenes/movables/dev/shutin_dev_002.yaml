# shutin_dev_002: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 4: agent_radius=0.210 kind=corner corner=0.688 room=3.140x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_dev_002
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.226, -0.856]
object: {name: target, shape: {box: [0.209, 0.209, 0.200]}, start: [1.221, 0.767]}
goal: {center: [0.612, -0.334], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.778, 0.100, 0.200]}, start: [-1.171, -0.462]}   # bar
  - {name: side, shape: {box: [0.100, 0.673, 0.200]}, start: [-0.832, -0.853]}   # bar
