# doorways_test2_033: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000033: agent_radius=0.180 doors=4 doorway=0.516 room=1.720x2.236
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_033
bounds: [-4.500, -1.118, 4.500, 1.118]
robot: robots/disc_agent_r180.urdf
agent_start: [3.998, 0.644]
object: {name: target, shape: {cylinder: [0.165, 0.200]}, start: [3.961, -0.394]}
goal: {center: [-3.634, 0.401], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.722, 0.4]}, pose: [2.730, -0.757]}
  - {shape: {box: [0.100, 0.998, 0.4]}, pose: [2.730, 0.619]}
  - {shape: {box: [0.100, 1.296, 0.4]}, pose: [0.910, -0.470]}
  - {shape: {box: [0.100, 0.424, 0.4]}, pose: [0.910, 0.906]}
  - {shape: {box: [0.100, 0.545, 0.4]}, pose: [-0.910, -0.846]}
  - {shape: {box: [0.100, 1.175, 0.4]}, pose: [-0.910, 0.531]}
  - {shape: {box: [0.100, 0.494, 0.4]}, pose: [-2.730, -0.871]}
  - {shape: {box: [0.100, 1.226, 0.4]}, pose: [-2.730, 0.505]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.716, 0.200]}, start: [2.860, -0.138]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.716, 0.200]}, start: [0.780, 0.436]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.456, 0.200]}, start: [-0.910, -0.315]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.456, 0.200]}, start: [-2.730, -0.366]}   # bar
