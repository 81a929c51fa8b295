# doorways_test2_012: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000012: agent_radius=0.240 doors=4 doorway=0.636 room=1.960x2.596
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_012
bounds: [-5.100, -1.298, 5.100, 1.298]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.473, 0.806]
object: {name: target, shape: {cylinder: [0.185, 0.200]}, start: [-4.443, -0.486]}
goal: {center: [3.719, -0.279], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.617, 0.4]}, pose: [-3.090, -0.990]}
  - {shape: {box: [0.100, 1.343, 0.4]}, pose: [-3.090, 0.627]}
  - {shape: {box: [0.100, 0.772, 0.4]}, pose: [-1.030, -0.912]}
  - {shape: {box: [0.100, 1.188, 0.4]}, pose: [-1.030, 0.704]}
  - {shape: {box: [0.100, 1.107, 0.4]}, pose: [1.030, -0.745]}
  - {shape: {box: [0.100, 0.853, 0.4]}, pose: [1.030, 0.872]}
  - {shape: {box: [0.100, 0.759, 0.4]}, pose: [3.090, -0.919]}
  - {shape: {box: [0.100, 1.201, 0.4]}, pose: [3.090, 0.698]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.576, 0.200]}, start: [-3.090, -0.363]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.836, 0.200]}, start: [-1.160, -0.208]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.576, 0.200]}, start: [1.030, 0.127]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.836, 0.200]}, start: [2.960, -0.221]}   # bar
