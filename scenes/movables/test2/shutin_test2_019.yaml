# shutin_test2_019: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000028: agent_radius=0.200 kind=corner corner=0.516 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_019
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r200.urdf
agent_start: [1.242, 0.942]
object: {name: target, shape: {cylinder: [0.109, 0.200]}, start: [-0.095, -0.516]}
goal: {center: [-0.684, 0.470], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.606, 0.100, 0.200]}, start: [1.187, 0.634]}   # bar
  - {name: side, shape: {box: [0.100, 0.501, 0.200]}, start: [0.934, 0.939]}   # bar
