# doorways_test_002: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000002: agent_radius=0.100 doors=5 doorway=0.319 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_002
bounds: [-4.450, -0.900, 4.450, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [-4.012, 0.418]
object: {name: target, shape: {box: [0.143, 0.143, 0.200]}, start: [-3.967, -0.441]}
goal: {center: [3.971, -0.023], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.925, 0.4]}, pose: [-3.000, -0.438]}
  - {shape: {box: [0.100, 0.556, 0.4]}, pose: [-3.000, 0.622]}
  - {shape: {box: [0.100, 1.113, 0.4]}, pose: [-1.500, -0.343]}
  - {shape: {box: [0.100, 0.368, 0.4]}, pose: [-1.500, 0.716]}
  - {shape: {box: [0.100, 0.893, 0.4]}, pose: [0.000, -0.453]}
  - {shape: {box: [0.100, 0.588, 0.4]}, pose: [0.000, 0.606]}
  - {shape: {box: [0.100, 0.857, 0.4]}, pose: [1.500, -0.471]}
  - {shape: {box: [0.100, 0.624, 0.4]}, pose: [1.500, 0.588]}
  - {shape: {box: [0.100, 0.784, 0.4]}, pose: [3.000, -0.508]}
  - {shape: {box: [0.100, 0.697, 0.4]}, pose: [3.000, 0.552]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.519, 0.200]}, start: [-2.870, 0.184]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.519, 0.200]}, start: [-1.370, 0.373]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.519, 0.200]}, start: [0.130, 0.153]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.519, 0.200]}, start: [1.370, 0.117]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.519, 0.200]}, start: [3.130, 0.044]}   # bar
