# doorways_test_009: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000009: agent_radius=0.250 doors=4 doorway=0.648 room=2.000x2.648
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_009
bounds: [-5.200, -1.324, 5.200, 1.324]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.665, -0.799]
object: {name: target, shape: {box: [0.327, 0.327, 0.200]}, start: [-4.553, 0.584]}
goal: {center: [4.566, -0.871], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.513, 0.4]}, pose: [-3.150, 0.568]}
  - {shape: {box: [0.100, 0.487, 0.4]}, pose: [-3.150, -1.081]}
  - {shape: {box: [0.100, 0.753, 0.4]}, pose: [-1.050, 0.948]}
  - {shape: {box: [0.100, 1.247, 0.4]}, pose: [-1.050, -0.701]}
  - {shape: {box: [0.100, 0.950, 0.4]}, pose: [1.050, 0.849]}
  - {shape: {box: [0.100, 1.050, 0.4]}, pose: [1.050, -0.799]}
  - {shape: {box: [0.100, 1.122, 0.4]}, pose: [3.150, 0.763]}
  - {shape: {box: [0.100, 0.878, 0.4]}, pose: [3.150, -0.885]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.848, 0.200]}, start: [-3.280, -0.513]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.588, 0.200]}, start: [-1.050, 0.247]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.588, 0.200]}, start: [1.050, 0.050]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.588, 0.200]}, start: [3.150, -0.122]}   # bar
