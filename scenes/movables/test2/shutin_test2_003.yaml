# shutin_test2_003: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000003: agent_radius=0.100 kind=corner corner=0.361 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_003
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.319, -1.019]
object: {name: target, shape: {cylinder: [0.123, 0.200]}, start: [1.112, 0.368]}
goal: {center: [1.145, -0.531], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.451, 0.100, 0.200]}, start: [-1.264, -0.789]}   # bar
  - {name: side, shape: {box: [0.100, 0.346, 0.200]}, start: [-1.089, -1.017]}   # bar
