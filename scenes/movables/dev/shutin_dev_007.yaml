# shutin_dev_007: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 9: agent_radius=0.220 kind=closet closet=0.706 door=0.520 room=3.280x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_dev_007
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.287, 0.847]
object: {name: target, shape: {cylinder: [0.108, 0.200]}, start: [0.055, -0.715]}
goal: {center: [1.059, 0.354], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.093, 0.4]}, pose: [-0.884, 1.154]}
  - {shape: {box: [0.100, 0.193, 0.4]}, pose: [-0.884, 0.490]}
  - {shape: {box: [0.706, 0.100, 0.4]}, pose: [-1.287, 0.444]}
movables:
  - {name: door, shape: {box: [0.100, 0.460, 0.200]}, start: [-0.884, 0.847]}   # bar
