# shutin_test2_031: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000046: agent_radius=0.100 kind=closet closet=0.464 door=0.280 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_031
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.268, -0.968]
object: {name: target, shape: {cylinder: [0.079, 0.200]}, start: [0.956, 0.549]}
goal: {center: [1.114, -0.682], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.092, 0.4]}, pose: [-0.986, -1.154]}
  - {shape: {box: [0.100, 0.192, 0.4]}, pose: [-0.986, -0.732]}
  - {shape: {box: [0.464, 0.100, 0.4]}, pose: [-1.268, -0.686]}
movables:
  - {name: door, shape: {box: [0.100, 0.220, 0.200]}, start: [-0.986, -0.968]}   # bar
