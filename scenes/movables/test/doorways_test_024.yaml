# doorways_test_024: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000024: agent_radius=0.190 doors=3 doorway=0.533 room=1.760x2.293
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_024
bounds: [-3.670, -1.147, 3.670, 1.147]
robot: robots/disc_agent_r190.urdf
agent_start: [3.085, 0.556]
object: {name: target, shape: {cylinder: [0.170, 0.200]}, start: [3.082, -0.626]}
goal: {center: [-2.458, 0.603], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.081, 0.4]}, pose: [1.860, 0.606]}
  - {shape: {box: [0.100, 0.680, 0.4]}, pose: [1.860, -0.807]}
  - {shape: {box: [0.100, 0.915, 0.4]}, pose: [0.000, 0.689]}
  - {shape: {box: [0.100, 0.846, 0.4]}, pose: [0.000, -0.724]}
  - {shape: {box: [0.100, 1.268, 0.4]}, pose: [-1.860, 0.512]}
  - {shape: {box: [0.100, 0.492, 0.4]}, pose: [-1.860, -0.901]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.733, 0.200]}, start: [1.730, -0.200]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.733, 0.200]}, start: [-0.130, -0.034]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.473, 0.200]}, start: [-1.860, -0.388]}   # bar
