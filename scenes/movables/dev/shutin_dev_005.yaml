# shutin_dev_005: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 7: agent_radius=0.120 kind=corner corner=0.516 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_dev_005
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [1.242, 0.942]
object: {name: target, shape: {box: [0.244, 0.244, 0.200]}, start: [-0.520, -0.858]}
goal: {center: [-0.729, 0.361], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.606, 0.100, 0.200]}, start: [1.187, 0.634]}   # bar
  - {name: side, shape: {box: [0.100, 0.501, 0.200]}, start: [0.934, 0.939]}   # bar
