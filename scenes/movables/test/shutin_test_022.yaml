# shutin_test_022: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000033: agent_radius=0.230 kind=corner corner=0.606 room=3.420x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_022
bounds: [-1.710, -1.200, 1.710, 1.200]
robot: robots/disc_agent_r230.urdf
agent_start: [1.407, 0.897]
object: {name: target, shape: {box: [0.224, 0.224, 0.200]}, start: [0.130, -0.377]}
goal: {center: [-0.718, 0.650], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.696, 0.100, 0.200]}, start: [1.352, 0.544]}   # bar
  - {name: side, shape: {box: [0.100, 0.591, 0.200]}, start: [1.054, 0.894]}   # bar
