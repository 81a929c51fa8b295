# shutin_dev_008: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 11: agent_radius=0.180 kind=closet closet=0.524 door=0.440 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_dev_008
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r180.urdf
agent_start: [1.238, -0.938]
object: {name: target, shape: {box: [0.175, 0.175, 0.200]}, start: [-1.110, 0.895]}
goal: {center: [-0.965, -0.311], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.042, 0.4]}, pose: [0.926, -1.179]}
  - {shape: {box: [0.100, 0.142, 0.4]}, pose: [0.926, -0.647]}
  - {shape: {box: [0.524, 0.100, 0.4]}, pose: [1.238, -0.626]}
movables:
  - {name: door, shape: {box: [0.100, 0.380, 0.200]}, start: [0.926, -0.938]}   # bar
