# shutin_test2_012: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000018: agent_radius=0.120 kind=corner corner=0.361 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_012
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.319, -1.019]
object: {name: target, shape: {box: [0.285, 0.285, 0.200]}, start: [0.565, 0.405]}
goal: {center: [0.882, -0.845], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.451, 0.100, 0.200]}, start: [-1.264, -0.789]}   # bar
  - {name: side, shape: {box: [0.100, 0.346, 0.200]}, start: [-1.089, -1.017]}   # bar
