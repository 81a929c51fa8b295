# shutin_test2_009: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000015: agent_radius=0.180 kind=corner corner=0.578 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_009
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.211, 0.911]
object: {name: target, shape: {cylinder: [0.143, 0.200]}, start: [-0.886, -0.830]}
goal: {center: [-0.761, 0.869], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.668, 0.100, 0.200]}, start: [1.156, 0.572]}   # bar
  - {name: side, shape: {box: [0.100, 0.563, 0.200]}, start: [0.872, 0.908]}   # bar
