# doorways_test_026: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000026: agent_radius=0.100 doors=6 doorway=0.348 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_026
bounds: [-5.200, -0.900, 5.200, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [-4.711, 0.091]
object: {name: target, shape: {box: [0.217, 0.217, 0.200]}, start: [-4.747, 0.637]}
goal: {center: [4.568, 0.006], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.502, 0.4]}, pose: [-3.750, 0.649]}
  - {shape: {box: [0.100, 0.950, 0.4]}, pose: [-3.750, -0.425]}
  - {shape: {box: [0.100, 0.897, 0.4]}, pose: [-2.250, 0.452]}
  - {shape: {box: [0.100, 0.555, 0.4]}, pose: [-2.250, -0.622]}
  - {shape: {box: [0.100, 0.379, 0.4]}, pose: [-0.750, 0.711]}
  - {shape: {box: [0.100, 1.073, 0.4]}, pose: [-0.750, -0.364]}
  - {shape: {box: [0.100, 0.876, 0.4]}, pose: [0.750, 0.462]}
  - {shape: {box: [0.100, 0.576, 0.4]}, pose: [0.750, -0.612]}
  - {shape: {box: [0.100, 0.411, 0.4]}, pose: [2.250, 0.695]}
  - {shape: {box: [0.100, 1.041, 0.4]}, pose: [2.250, -0.380]}
  - {shape: {box: [0.100, 0.909, 0.4]}, pose: [3.750, 0.445]}
  - {shape: {box: [0.100, 0.543, 0.4]}, pose: [3.750, -0.629]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.288, 0.200]}, start: [-3.750, 0.224]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.548, 0.200]}, start: [-2.380, -0.171]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.548, 0.200]}, start: [-0.880, 0.347]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.288, 0.200]}, start: [0.750, -0.150]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.548, 0.200]}, start: [2.120, 0.315]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.548, 0.200]}, start: [3.620, -0.183]}   # bar
