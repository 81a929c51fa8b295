# doorways_dev_002: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 2: agent_radius=0.230 doors=4 doorway=0.596 room=1.920x2.516
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_002
bounds: [-5.000, -1.258, 5.000, 1.258]
robot: robots/disc_agent_r230.urdf
agent_start: [4.431, -0.777]
object: {name: target, shape: {box: [0.424, 0.424, 0.200]}, start: [4.364, 0.796]}
goal: {center: [-3.628, 0.638], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.536, 0.4]}, pose: [3.030, -0.490]}
  - {shape: {box: [0.100, 0.384, 0.4]}, pose: [3.030, 1.066]}
  - {shape: {box: [0.100, 1.244, 0.4]}, pose: [1.010, -0.636]}
  - {shape: {box: [0.100, 0.676, 0.4]}, pose: [1.010, 0.920]}
  - {shape: {box: [0.100, 0.506, 0.4]}, pose: [-1.010, -1.005]}
  - {shape: {box: [0.100, 1.414, 0.4]}, pose: [-1.010, 0.551]}
  - {shape: {box: [0.100, 0.684, 0.4]}, pose: [-3.030, -0.916]}
  - {shape: {box: [0.100, 1.236, 0.4]}, pose: [-3.030, 0.640]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.536, 0.200]}, start: [3.030, 0.576]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.796, 0.200]}, start: [1.140, 0.284]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.536, 0.200]}, start: [-1.010, -0.454]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.536, 0.200]}, start: [-3.030, -0.276]}   # bar
