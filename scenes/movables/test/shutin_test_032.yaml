# shutin_test_032: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000049: agent_radius=0.210 kind=closet closet=0.577 door=0.500 room=3.140x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_032
bounds: [-1.570, -1.200, 1.570, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [1.281, -0.911]
object: {name: target, shape: {box: [0.166, 0.166, 0.200]}, start: [0.027, 0.724]}
goal: {center: [-0.486, -0.443], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.038, 0.4]}, pose: [0.943, -1.181]}
  - {shape: {box: [0.100, 0.139, 0.4]}, pose: [0.943, -0.593]}
  - {shape: {box: [0.577, 0.100, 0.4]}, pose: [1.282, -0.573]}
movables:
  - {name: door, shape: {box: [0.100, 0.440, 0.200]}, start: [0.943, -0.912]}   # bar
