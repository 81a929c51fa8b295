# shutin_test2_025: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000039: agent_radius=0.140 kind=closet closet=0.418 door=0.360 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_025
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.291, 0.991]
object: {name: target, shape: {box: [0.245, 0.245, 0.200]}, start: [-0.062, -0.782]}
goal: {center: [-0.409, 0.387], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.029, 0.4]}, pose: [1.032, 1.186]}
  - {shape: {box: [0.100, 0.129, 0.4]}, pose: [1.032, 0.746]}
  - {shape: {box: [0.418, 0.100, 0.4]}, pose: [1.291, 0.732]}
movables:
  - {name: door, shape: {box: [0.100, 0.300, 0.200]}, start: [1.032, 0.991]}   # bar
