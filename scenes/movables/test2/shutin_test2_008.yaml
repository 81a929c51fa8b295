# shutin_test2_008: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000013: agent_radius=0.100 kind=corner corner=0.423 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_008
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [1.288, 0.988]
object: {name: target, shape: {cylinder: [0.132, 0.200]}, start: [-0.783, -0.528]}
goal: {center: [-1.006, 0.649], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.513, 0.100, 0.200]}, start: [1.233, 0.727]}   # bar
  - {name: side, shape: {box: [0.100, 0.408, 0.200]}, start: [1.027, 0.986]}   # bar
