# doorways_dev_003: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 3: agent_radius=0.170 doors=4 doorway=0.480 room=1.680x2.160
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_003
bounds: [-4.400, -1.080, 4.400, 1.080]
robot: robots/disc_agent_r170.urdf
agent_start: [-3.800, 0.190]
object: {name: target, shape: {cylinder: [0.134, 0.200]}, start: [-3.861, -0.398]}
goal: {center: [3.824, -0.526], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.913, 0.4]}, pose: [-2.670, -0.624]}
  - {shape: {box: [0.100, 0.767, 0.4]}, pose: [-2.670, 0.696]}
  - {shape: {box: [0.100, 0.893, 0.4]}, pose: [-0.890, -0.634]}
  - {shape: {box: [0.100, 0.787, 0.4]}, pose: [-0.890, 0.687]}
  - {shape: {box: [0.100, 0.902, 0.4]}, pose: [0.890, -0.629]}
  - {shape: {box: [0.100, 0.778, 0.4]}, pose: [0.890, 0.691]}
  - {shape: {box: [0.100, 0.612, 0.4]}, pose: [2.670, -0.774]}
  - {shape: {box: [0.100, 1.068, 0.4]}, pose: [2.670, 0.546]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.680, 0.200]}, start: [-2.540, 0.073]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.420, 0.200]}, start: [-0.890, 0.053]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.680, 0.200]}, start: [1.020, 0.062]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.420, 0.200]}, start: [2.670, -0.228]}   # bar
