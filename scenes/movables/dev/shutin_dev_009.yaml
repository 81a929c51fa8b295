# shutin_dev_009: movables dev problem of `regrasp scenes --family shutin --set dev`.
# shutin seed 13: agent_radius=0.220 kind=closet closet=0.573 door=0.520 room=3.280x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_dev_009
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.353, 0.913]
object: {name: target, shape: {box: [0.278, 0.278, 0.200]}, start: [1.308, -0.815]}
goal: {center: [0.908, 0.893], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.026, 0.4]}, pose: [-1.017, 1.187]}
  - {shape: {box: [0.100, 0.127, 0.4]}, pose: [-1.017, 0.591]}
  - {shape: {box: [0.573, 0.100, 0.4]}, pose: [-1.354, 0.577]}
movables:
  - {name: door, shape: {box: [0.100, 0.460, 0.200]}, start: [-1.017, 0.914]}   # bar
