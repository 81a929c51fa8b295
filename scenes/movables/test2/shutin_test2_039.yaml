# shutin_test2_039: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000058: agent_radius=0.190 kind=corner corner=0.535 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_039
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.232, 0.932]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [0.973, -0.849]}
goal: {center: [1.165, 0.394], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.625, 0.100, 0.200]}, start: [-1.177, 0.615]}   # bar
  - {name: side, shape: {box: [0.100, 0.520, 0.200]}, start: [-0.915, 0.930]}   # bar
