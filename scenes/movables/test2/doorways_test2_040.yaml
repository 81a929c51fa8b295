# doorways_test2_040: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000040: agent_radius=0.120 doors=4 doorway=0.384 room=1.480x1.864
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_040
bounds: [-3.900, -0.932, 3.900, 0.932]
robot: robots/disc_agent_r120.urdf
agent_start: [3.367, 0.678]
object: {name: target, shape: {box: [0.228, 0.228, 0.200]}, start: [3.377, -0.430]}
goal: {center: [-2.992, -0.430], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.114, 0.4]}, pose: [2.370, -0.375]}
  - {shape: {box: [0.100, 0.366, 0.4]}, pose: [2.370, 0.749]}
  - {shape: {box: [0.100, 0.715, 0.4]}, pose: [0.790, -0.575]}
  - {shape: {box: [0.100, 0.765, 0.4]}, pose: [0.790, 0.550]}
  - {shape: {box: [0.100, 0.665, 0.4]}, pose: [-0.790, -0.600]}
  - {shape: {box: [0.100, 0.815, 0.4]}, pose: [-0.790, 0.525]}
  - {shape: {box: [0.100, 0.543, 0.4]}, pose: [-2.370, -0.661]}
  - {shape: {box: [0.100, 0.937, 0.4]}, pose: [-2.370, 0.464]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.584, 0.200]}, start: [2.240, 0.374]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.584, 0.200]}, start: [0.660, -0.025]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.324, 0.200]}, start: [-0.790, -0.075]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.584, 0.200]}, start: [-2.500, -0.197]}   # bar
