# doorways_dev_008: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 8: agent_radius=0.190 doors=4 doorway=0.482 room=1.760x2.242
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_008
bounds: [-4.600, -1.121, 4.600, 1.121]
robot: robots/disc_agent_r190.urdf
agent_start: [4.132, -0.420]
object: {name: target, shape: {box: [0.237, 0.237, 0.200]}, start: [4.021, 0.526]}
goal: {center: [-4.003, 0.435], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.133, 0.4]}, pose: [2.790, -0.555]}
  - {shape: {box: [0.100, 0.627, 0.4]}, pose: [2.790, 0.808]}
  - {shape: {box: [0.100, 1.071, 0.4]}, pose: [0.930, -0.585]}
  - {shape: {box: [0.100, 0.689, 0.4]}, pose: [0.930, 0.777]}
  - {shape: {box: [0.100, 0.949, 0.4]}, pose: [-0.930, -0.647]}
  - {shape: {box: [0.100, 0.811, 0.4]}, pose: [-0.930, 0.716]}
  - {shape: {box: [0.100, 0.405, 0.4]}, pose: [-2.790, -0.919]}
  - {shape: {box: [0.100, 1.355, 0.4]}, pose: [-2.790, 0.444]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.422, 0.200]}, start: [2.790, 0.253]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.682, 0.200]}, start: [1.060, 0.191]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.682, 0.200]}, start: [-1.060, 0.069]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.422, 0.200]}, start: [-2.790, -0.475]}   # bar
