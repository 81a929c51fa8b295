# doorways_dev_007: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 7: agent_radius=0.200 doors=5 doorway=0.537 room=1.800x2.337
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_007
bounds: [-5.650, -1.169, 5.650, 1.169]
robot: robots/disc_agent_r200.urdf
agent_start: [5.055, 0.583]
object: {name: target, shape: {cylinder: [0.149, 0.200]}, start: [5.109, -0.539]}
goal: {center: [-4.625, 0.340], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.663, 0.4]}, pose: [3.800, -0.837]}
  - {shape: {box: [0.100, 1.138, 0.4]}, pose: [3.800, 0.600]}
  - {shape: {box: [0.100, 0.643, 0.4]}, pose: [1.900, -0.847]}
  - {shape: {box: [0.100, 1.157, 0.4]}, pose: [1.900, 0.590]}
  - {shape: {box: [0.100, 0.893, 0.4]}, pose: [0.000, -0.722]}
  - {shape: {box: [0.100, 0.908, 0.4]}, pose: [0.000, 0.715]}
  - {shape: {box: [0.100, 0.625, 0.4]}, pose: [-1.900, -0.856]}
  - {shape: {box: [0.100, 1.176, 0.4]}, pose: [-1.900, 0.581]}
  - {shape: {box: [0.100, 1.442, 0.4]}, pose: [-3.800, -0.448]}
  - {shape: {box: [0.100, 0.359, 0.4]}, pose: [-3.800, 0.989]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.477, 0.200]}, start: [3.800, -0.238]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.737, 0.200]}, start: [2.030, -0.257]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.477, 0.200]}, start: [0.000, -0.008]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.737, 0.200]}, start: [-1.770, -0.276]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.737, 0.200]}, start: [-3.930, 0.541]}   # bar
