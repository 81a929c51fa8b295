# shutin_test2_030: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000045: agent_radius=0.110 kind=corner corner=0.423 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_030
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r110.urdf
agent_start: [1.288, 0.988]
object: {name: target, shape: {box: [0.200, 0.200, 0.200]}, start: [-0.346, -0.781]}
goal: {center: [-0.934, 0.762], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.513, 0.100, 0.200]}, start: [1.233, 0.727]}   # bar
  - {name: side, shape: {box: [0.100, 0.408, 0.200]}, start: [1.027, 0.986]}   # bar
