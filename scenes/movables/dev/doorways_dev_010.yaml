# doorways_dev_010: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 10: agent_radius=0.180 doors=6 doorway=0.477 room=1.720x2.197
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_010
bounds: [-6.320, -1.099, 6.320, 1.099]
robot: robots/disc_agent_r180.urdf
agent_start: [-5.832, 0.654]
object: {name: target, shape: {box: [0.261, 0.261, 0.200]}, start: [-5.838, -0.224]}
goal: {center: [5.555, -0.246], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.810, 0.4]}, pose: [-4.550, 0.694]}
  - {shape: {box: [0.100, 0.911, 0.4]}, pose: [-4.550, -0.643]}
  - {shape: {box: [0.100, 1.135, 0.4]}, pose: [-2.730, 0.531]}
  - {shape: {box: [0.100, 0.586, 0.4]}, pose: [-2.730, -0.806]}
  - {shape: {box: [0.100, 1.257, 0.4]}, pose: [-0.910, 0.470]}
  - {shape: {box: [0.100, 0.464, 0.4]}, pose: [-0.910, -0.867]}
  - {shape: {box: [0.100, 0.460, 0.4]}, pose: [0.910, 0.868]}
  - {shape: {box: [0.100, 1.260, 0.4]}, pose: [0.910, -0.469]}
  - {shape: {box: [0.100, 0.609, 0.4]}, pose: [2.730, 0.794]}
  - {shape: {box: [0.100, 1.111, 0.4]}, pose: [2.730, -0.543]}
  - {shape: {box: [0.100, 0.886, 0.4]}, pose: [4.550, 0.656]}
  - {shape: {box: [0.100, 0.835, 0.4]}, pose: [4.550, -0.681]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.417, 0.200]}, start: [-4.550, 0.050]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.677, 0.200]}, start: [-2.600, -0.274]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.677, 0.200]}, start: [-0.780, -0.397]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.417, 0.200]}, start: [0.910, 0.400]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.677, 0.200]}, start: [2.860, 0.251]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.677, 0.200]}, start: [4.420, -0.026]}   # bar
