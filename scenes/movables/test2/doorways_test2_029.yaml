# doorways_test2_029: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000029: agent_radius=0.100 doors=3 doorway=0.335 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_029
bounds: [-2.950, -0.900, 2.950, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [2.448, 0.099]
object: {name: target, shape: {cylinder: [0.088, 0.200]}, start: [2.503, -0.318]}
goal: {center: [-2.273, 0.403], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.818, 0.4]}, pose: [1.500, -0.491]}
  - {shape: {box: [0.100, 0.647, 0.4]}, pose: [1.500, 0.576]}
  - {shape: {box: [0.100, 0.996, 0.4]}, pose: [0.000, -0.402]}
  - {shape: {box: [0.100, 0.470, 0.4]}, pose: [0.000, 0.665]}
  - {shape: {box: [0.100, 0.815, 0.4]}, pose: [-1.500, -0.493]}
  - {shape: {box: [0.100, 0.651, 0.4]}, pose: [-1.500, 0.575]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.535, 0.200]}, start: [1.370, 0.085]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.535, 0.200]}, start: [-0.130, 0.263]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.275, 0.200]}, start: [-1.500, 0.082]}   # bar
