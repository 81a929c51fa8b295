# shutin_test2_032: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000047: agent_radius=0.170 kind=closet closet=0.494 door=0.420 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_032
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.253, 0.953]
object: {name: target, shape: {cylinder: [0.090, 0.200]}, start: [0.430, -0.492]}
goal: {center: [0.014, 0.863], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.037, 0.4]}, pose: [-0.956, 1.182]}
  - {shape: {box: [0.100, 0.137, 0.4]}, pose: [-0.956, 0.674]}
  - {shape: {box: [0.494, 0.100, 0.4]}, pose: [-1.253, 0.656]}
movables:
  - {name: door, shape: {box: [0.100, 0.360, 0.200]}, start: [-0.956, 0.953]}   # bar
