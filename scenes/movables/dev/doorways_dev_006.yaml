# doorways_dev_006: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 6: agent_radius=0.210 doors=6 doorway=0.577 room=1.840x2.417
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_006
bounds: [-6.740, -1.209, 6.740, 1.209]
robot: robots/disc_agent_r210.urdf
agent_start: [-6.109, 0.704]
object: {name: target, shape: {cylinder: [0.139, 0.200]}, start: [-6.109, -0.634]}
goal: {center: [5.657, -0.625], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.961, 0.4]}, pose: [-4.850, 0.728]}
  - {shape: {box: [0.100, 0.879, 0.4]}, pose: [-4.850, -0.769]}
  - {shape: {box: [0.100, 0.948, 0.4]}, pose: [-2.910, 0.735]}
  - {shape: {box: [0.100, 0.892, 0.4]}, pose: [-2.910, -0.762]}
  - {shape: {box: [0.100, 0.392, 0.4]}, pose: [-0.970, 1.013]}
  - {shape: {box: [0.100, 1.448, 0.4]}, pose: [-0.970, -0.484]}
  - {shape: {box: [0.100, 0.692, 0.4]}, pose: [0.970, 0.863]}
  - {shape: {box: [0.100, 1.148, 0.4]}, pose: [0.970, -0.634]}
  - {shape: {box: [0.100, 1.470, 0.4]}, pose: [2.910, 0.474]}
  - {shape: {box: [0.100, 0.370, 0.4]}, pose: [2.910, -1.023]}
  - {shape: {box: [0.100, 0.780, 0.4]}, pose: [4.850, 0.819]}
  - {shape: {box: [0.100, 1.060, 0.4]}, pose: [4.850, -0.678]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.777, 0.200]}, start: [-4.980, -0.041]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.517, 0.200]}, start: [-2.910, -0.028]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.777, 0.200]}, start: [-0.840, 0.528]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.517, 0.200]}, start: [0.970, 0.228]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.517, 0.200]}, start: [2.910, -0.550]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.517, 0.200]}, start: [4.850, 0.140]}   # bar
