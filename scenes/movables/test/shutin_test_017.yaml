# shutin_test_017: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000027: agent_radius=0.100 kind=closet closet=0.340 door=0.280 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_017
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [1.330, 1.030]
object: {name: target, shape: {cylinder: [0.136, 0.200]}, start: [-0.438, -0.776]}
goal: {center: [-0.174, 0.322], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.030, 0.4]}, pose: [1.110, 1.185]}
  - {shape: {box: [0.100, 0.130, 0.4]}, pose: [1.110, 0.825]}
  - {shape: {box: [0.340, 0.100, 0.4]}, pose: [1.330, 0.810]}
movables:
  - {name: door, shape: {box: [0.100, 0.220, 0.200]}, start: [1.110, 1.030]}   # bar
