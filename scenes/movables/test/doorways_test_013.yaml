# doorways_test_013: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000013: agent_radius=0.200 doors=5 doorway=0.519 room=1.800x2.319
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_013
bounds: [-5.650, -1.160, 5.650, 1.160]
robot: robots/disc_agent_r200.urdf
agent_start: [-5.047, 0.350]
object: {name: target, shape: {box: [0.324, 0.324, 0.200]}, start: [-5.129, -0.525]}
goal: {center: [4.354, 0.252], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.781, 0.4]}, pose: [-3.800, 0.769]}
  - {shape: {box: [0.100, 1.018, 0.4]}, pose: [-3.800, -0.650]}
  - {shape: {box: [0.100, 1.450, 0.4]}, pose: [-1.900, 0.435]}
  - {shape: {box: [0.100, 0.350, 0.4]}, pose: [-1.900, -0.984]}
  - {shape: {box: [0.100, 0.571, 0.4]}, pose: [0.000, 0.874]}
  - {shape: {box: [0.100, 1.228, 0.4]}, pose: [0.000, -0.545]}
  - {shape: {box: [0.100, 0.400, 0.4]}, pose: [1.900, 0.960]}
  - {shape: {box: [0.100, 1.400, 0.4]}, pose: [1.900, -0.459]}
  - {shape: {box: [0.100, 0.524, 0.4]}, pose: [3.800, 0.897]}
  - {shape: {box: [0.100, 1.275, 0.4]}, pose: [3.800, -0.522]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.719, 0.200]}, start: [-3.670, 0.119]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.459, 0.200]}, start: [-1.900, -0.550]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.719, 0.200]}, start: [-0.130, 0.329]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.719, 0.200]}, start: [2.030, 0.500]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.719, 0.200]}, start: [3.670, 0.375]}   # bar
