# shutin_test2_022: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000033: agent_radius=0.130 kind=corner corner=0.425 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_022
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r130.urdf
agent_start: [1.287, 0.987]
object: {name: target, shape: {cylinder: [0.113, 0.200]}, start: [-0.969, -0.677]}
goal: {center: [-0.968, 0.696], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.515, 0.100, 0.200]}, start: [1.232, 0.725]}   # bar
  - {name: side, shape: {box: [0.100, 0.410, 0.200]}, start: [1.025, 0.985]}   # bar
