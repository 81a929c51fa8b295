# shutin_test2_006: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000011: agent_radius=0.160 kind=corner corner=0.503 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_006
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [1.248, 0.948]
object: {name: target, shape: {box: [0.254, 0.254, 0.200]}, start: [-0.784, -0.846]}
goal: {center: [-0.488, 0.375], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.593, 0.100, 0.200]}, start: [1.193, 0.647]}   # bar
  - {name: side, shape: {box: [0.100, 0.488, 0.200]}, start: [0.947, 0.946]}   # bar
