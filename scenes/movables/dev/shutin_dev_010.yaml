# shutin_dev_010: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 14: agent_radius=0.130 kind=closet closet=0.432 door=0.340 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_dev_010
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.284, -0.984]
object: {name: target, shape: {box: [0.207, 0.207, 0.200]}, start: [1.140, 0.795]}
goal: {center: [0.184, -0.729], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.046, 0.4]}, pose: [-1.018, -1.177]}
  - {shape: {box: [0.100, 0.146, 0.4]}, pose: [-1.018, -0.741]}
  - {shape: {box: [0.432, 0.100, 0.4]}, pose: [-1.284, -0.718]}
movables:
  - {name: door, shape: {box: [0.100, 0.280, 0.200]}, start: [-1.018, -0.984]}   # bar
