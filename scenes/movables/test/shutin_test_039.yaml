# shutin_test_039: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000058: agent_radius=0.160 kind=closet closet=0.510 door=0.400 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_039
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r160.urdf
agent_start: [1.245, 0.945]
object: {name: target, shape: {cylinder: [0.139, 0.200]}, start: [-0.587, -0.332]}
goal: {center: [-0.777, 0.656], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.055, 0.4]}, pose: [0.940, 1.172]}
  - {shape: {box: [0.100, 0.155, 0.4]}, pose: [0.940, 0.668]}
  - {shape: {box: [0.510, 0.100, 0.4]}, pose: [1.245, 0.640]}
movables:
  - {name: door, shape: {box: [0.100, 0.340, 0.200]}, start: [0.940, 0.945]}   # bar
