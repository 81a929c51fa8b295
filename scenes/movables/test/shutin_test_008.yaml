# shutin_test_008: movables test problem of `regrasp scenes --family shutin --set test`.
# shutin seed 1000012: agent_radius=0.140 kind=closet closet=0.406 door=0.360 room=3.000x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test_008
bounds: [-1.500, -1.200, 1.500, 1.200]
robot: robots/disc_agent_r140.urdf
agent_start: [1.297, -0.997]
object: {name: target, shape: {box: [0.269, 0.269, 0.200]}, start: [-0.609, 0.763]}
goal: {center: [-0.757, -0.423], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.023, 0.4]}, pose: [1.044, -1.189]}
  - {shape: {box: [0.100, 0.123, 0.4]}, pose: [1.044, -0.756]}
  - {shape: {box: [0.406, 0.100, 0.4]}, pose: [1.297, -0.744]}
movables:
  - {name: door, shape: {box: [0.100, 0.300, 0.200]}, start: [1.044, -0.997]}   # bar
