# shutin_test2_026: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000040: agent_radius=0.190 kind=corner corner=0.606 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_026
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [1.197, -0.897]
object: {name: target, shape: {box: [0.265, 0.265, 0.200]}, start: [-0.519, 0.442]}
goal: {center: [-0.791, -0.595], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.696, 0.100, 0.200]}, start: [1.142, -0.544]}   # bar
  - {name: side, shape: {box: [0.100, 0.591, 0.200]}, start: [0.844, -0.894]}   # bar
