# doorways_test2_016: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000016: agent_radius=0.100 doors=5 doorway=0.340 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_016
bounds: [-4.450, -0.900, 4.450, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [4.008, 0.043]
object: {name: target, shape: {box: [0.193, 0.193, 0.200]}, start: [3.940, -0.501]}
goal: {center: [-3.741, -0.395], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.725, 0.4]}, pose: [3.000, -0.538]}
  - {shape: {box: [0.100, 0.735, 0.4]}, pose: [3.000, 0.533]}
  - {shape: {box: [0.100, 0.905, 0.4]}, pose: [1.500, -0.448]}
  - {shape: {box: [0.100, 0.555, 0.4]}, pose: [1.500, 0.622]}
  - {shape: {box: [0.100, 0.876, 0.4]}, pose: [0.000, -0.462]}
  - {shape: {box: [0.100, 0.584, 0.4]}, pose: [0.000, 0.608]}
  - {shape: {box: [0.100, 0.707, 0.4]}, pose: [-1.500, -0.547]}
  - {shape: {box: [0.100, 0.753, 0.4]}, pose: [-1.500, 0.524]}
  - {shape: {box: [0.100, 0.710, 0.4]}, pose: [-3.000, -0.545]}
  - {shape: {box: [0.100, 0.750, 0.4]}, pose: [-3.000, 0.525]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.540, 0.200]}, start: [2.870, -0.005]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.280, 0.200]}, start: [1.500, 0.175]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.540, 0.200]}, start: [0.130, 0.146]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.540, 0.200]}, start: [-1.630, -0.023]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.540, 0.200]}, start: [-3.130, -0.020]}   # bar
