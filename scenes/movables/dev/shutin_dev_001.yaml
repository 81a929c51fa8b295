# shutin_dev_001: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 2: agent_radius=0.200 kind=corner corner=0.556 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_dev_001
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r200.urdf
agent_start: [1.222, -0.922]
object: {name: target, shape: {cylinder: [0.112, 0.200]}, start: [-0.117, 0.468]}
goal: {center: [-0.111, -0.510], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.646, 0.100, 0.200]}, start: [1.167, -0.594]}   # bar
  - {name: side, shape: {box: [0.100, 0.541, 0.200]}, start: [0.894, -0.919]}   # bar
