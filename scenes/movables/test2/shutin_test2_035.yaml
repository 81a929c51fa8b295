# shutin_test2_035: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000050: agent_radius=0.190 kind=corner corner=0.574 room=3.000x2.400
# feasible by construction: the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid
name: shutin_test2_035
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.213, -0.913]
object: {name: target, shape: {cylinder: [0.126, 0.200]}, start: [0.967, 0.446]}
goal: {center: [0.392, -0.806], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: lid, shape: {box: [0.664, 0.100, 0.200]}, start: [-1.158, -0.576]}   # bar
  - {name: side, shape: {box: [0.100, 0.559, 0.200]}, start: [-0.876, -0.910]}   # bar
