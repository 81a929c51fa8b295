# shutin_test2_011: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000017: agent_radius=0.200 kind=corner corner=0.644 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_011
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.178, 0.878]
object: {name: target, shape: {cylinder: [0.132, 0.200]}, start: [1.007, -0.761]}
goal: {center: [0.193, 0.329], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.734, 0.100, 0.200]}, start: [-1.123, 0.506]}   # bar
  - {name: side, shape: {box: [0.100, 0.629, 0.200]}, start: [-0.806, 0.875]}   # bar
