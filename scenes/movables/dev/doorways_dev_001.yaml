# doorways_dev_001: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 1: agent_radius=0.150 doors=4 doorway=0.414 room=1.600x2.014
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_001
bounds: [-4.200, -1.007, 4.200, 1.007]
robot: robots/disc_agent_r150.urdf
agent_start: [3.620, -0.121]
object: {name: target, shape: {box: [0.274, 0.274, 0.200]}, start: [3.657, -0.670]}
goal: {center: [-3.262, 0.020], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.442, 0.4]}, pose: [2.550, 0.786]}
  - {shape: {box: [0.100, 1.158, 0.4]}, pose: [2.550, -0.428]}
  - {shape: {box: [0.100, 0.728, 0.4]}, pose: [0.850, 0.643]}
  - {shape: {box: [0.100, 0.872, 0.4]}, pose: [0.850, -0.571]}
  - {shape: {box: [0.100, 0.774, 0.4]}, pose: [-0.850, 0.620]}
  - {shape: {box: [0.100, 0.826, 0.4]}, pose: [-0.850, -0.594]}
  - {shape: {box: [0.100, 0.955, 0.4]}, pose: [-2.550, 0.529]}
  - {shape: {box: [0.100, 0.645, 0.4]}, pose: [-2.550, -0.685]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.614, 0.200]}, start: [2.680, 0.358]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.614, 0.200]}, start: [0.720, 0.072]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.614, 0.200]}, start: [-0.720, 0.026]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.614, 0.200]}, start: [-2.680, -0.155]}   # bar
