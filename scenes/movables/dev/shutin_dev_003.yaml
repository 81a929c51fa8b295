# shutin_dev_003: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 5: agent_radius=0.220 kind=closet closet=0.614 door=0.520 room=3.280x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_dev_003
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.333, -0.893]
object: {name: target, shape: {cylinder: [0.103, 0.200]}, start: [1.147, 0.752]}
goal: {center: [1.262, -0.567], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.047, 0.4]}, pose: [-0.976, -1.176]}
  - {shape: {box: [0.100, 0.147, 0.4]}, pose: [-0.976, -0.559]}
  - {shape: {box: [0.614, 0.100, 0.4]}, pose: [-1.333, -0.536]}
movables:
  - {name: door, shape: {box: [0.100, 0.460, 0.200]}, start: [-0.976, -0.893]}   # bar
