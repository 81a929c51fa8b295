# shutin_test2_010: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000016: agent_radius=0.190 kind=corner corner=0.507 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_010
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.246, -0.946]
object: {name: target, shape: {box: [0.272, 0.272, 0.200]}, start: [1.200, 0.387]}
goal: {center: [0.449, -0.846], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.597, 0.100, 0.200]}, start: [-1.191, -0.643]}   # bar
  - {name: side, shape: {box: [0.100, 0.492, 0.200]}, start: [-0.943, -0.944]}   # bar
