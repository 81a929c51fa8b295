# shutin_test_024: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000037: agent_radius=0.180 kind=corner corner=0.488 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test_024
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.256, 0.956]
object: {name: target, shape: {cylinder: [0.138, 0.200]}, start: [-1.129, -0.835]}
goal: {center: [-0.596, 0.828], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.578, 0.100, 0.200]}, start: [1.201, 0.662]}   # bar
  - {name: side, shape: {box: [0.100, 0.473, 0.200]}, start: [0.962, 0.953]}   # bar
