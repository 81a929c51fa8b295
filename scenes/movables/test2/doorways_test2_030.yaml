# doorways_test2_030: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000030: agent_radius=0.230 doors=3 doorway=0.574 room=1.920x2.494
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_030
bounds: [-3.990, -1.247, 3.990, 1.247]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.382, -0.544]
object: {name: target, shape: {cylinder: [0.186, 0.200]}, start: [-3.483, 0.445]}
goal: {center: [3.457, 0.596], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.635, 0.4]}, pose: [-2.020, -0.930]}
  - {shape: {box: [0.100, 1.285, 0.4]}, pose: [-2.020, 0.605]}
  - {shape: {box: [0.100, 1.496, 0.4]}, pose: [0.000, -0.499]}
  - {shape: {box: [0.100, 0.424, 0.4]}, pose: [0.000, 1.035]}
  - {shape: {box: [0.100, 0.649, 0.4]}, pose: [2.020, -0.923]}
  - {shape: {box: [0.100, 1.271, 0.4]}, pose: [2.020, 0.612]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.514, 0.200]}, start: [-2.020, -0.325]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.774, 0.200]}, start: [-0.130, 0.536]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.774, 0.200]}, start: [1.890, -0.311]}   # bar
