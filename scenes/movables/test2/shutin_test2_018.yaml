# shutin_test2_018: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000027: agent_radius=0.240 kind=corner corner=0.641 room=3.560x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_018
bounds: [-1.780, -1.200, 1.780, 1.200]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.459, 0.879]
object: {name: target, shape: {cylinder: [0.077, 0.200]}, start: [0.240, -0.305]}
goal: {center: [-0.120, 0.738], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.731, 0.100, 0.200]}, start: [-1.404, 0.509]}   # bar
  - {name: side, shape: {box: [0.100, 0.626, 0.200]}, start: [-1.089, 0.877]}   # bar
