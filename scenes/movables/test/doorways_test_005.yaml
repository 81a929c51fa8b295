# doorways_test_005: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000005: agent_radius=0.140 doors=4 doorway=0.409 room=1.560x1.969
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_005
bounds: [-4.100, -0.985, 4.100, 0.985]
robot: robots/disc_agent_r140.urdf
agent_start: [-3.588, 0.501]
object: {name: target, shape: {cylinder: [0.128, 0.200]}, start: [-3.624, -0.368]}
goal: {center: [3.506, -0.522], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.682, 0.4]}, pose: [-2.490, 0.643]}
  - {shape: {box: [0.100, 0.878, 0.4]}, pose: [-2.490, -0.546]}
  - {shape: {box: [0.100, 0.591, 0.4]}, pose: [-0.830, 0.689]}
  - {shape: {box: [0.100, 0.970, 0.4]}, pose: [-0.830, -0.500]}
  - {shape: {box: [0.100, 1.206, 0.4]}, pose: [0.830, 0.382]}
  - {shape: {box: [0.100, 0.355, 0.4]}, pose: [0.830, -0.807]}
  - {shape: {box: [0.100, 0.882, 0.4]}, pose: [2.490, 0.543]}
  - {shape: {box: [0.100, 0.678, 0.4]}, pose: [2.490, -0.646]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.349, 0.200]}, start: [-2.490, 0.098]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.349, 0.200]}, start: [-0.830, 0.189]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.349, 0.200]}, start: [0.830, -0.425]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.609, 0.200]}, start: [2.360, -0.102]}   # bar
