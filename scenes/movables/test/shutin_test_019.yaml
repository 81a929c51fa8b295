# shutin_test_019: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000030: agent_radius=0.220 kind=corner corner=0.588 room=3.280x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_019
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [1.346, -0.906]
object: {name: target, shape: {cylinder: [0.106, 0.200]}, start: [-0.888, 0.818]}
goal: {center: [-0.071, -0.445], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.678, 0.100, 0.200]}, start: [1.291, -0.562]}   # bar
  - {name: side, shape: {box: [0.100, 0.573, 0.200]}, start: [1.002, -0.903]}   # bar
