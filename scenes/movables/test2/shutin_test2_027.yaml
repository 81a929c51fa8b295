# shutin_test2_027: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000041: agent_radius=0.220 kind=corner corner=0.541 room=3.280x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_027
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [1.369, 0.929]
object: {name: target, shape: {box: [0.190, 0.190, 0.200]}, start: [-0.465, -0.601]}
goal: {center: [-1.060, 0.762], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.631, 0.100, 0.200]}, start: [1.314, 0.609]}   # bar
  - {name: side, shape: {box: [0.100, 0.526, 0.200]}, start: [1.049, 0.927]}   # bar
