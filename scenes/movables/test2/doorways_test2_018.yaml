# doorways_test2_018: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000018: agent_radius=0.140 doors=1 doorway=0.395 room=1.560x1.955
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_018
bounds: [-1.610, -0.978, 1.610, 0.978]
robot: robots/disc_agent_r140.urdf
agent_start: [1.124, 0.171]
object: {name: target, shape: {cylinder: [0.120, 0.200]}, start: [1.092, -0.613]}
goal: {center: [-0.879, 0.070], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.855, 0.4]}, pose: [0.000, 0.550]}
  - {shape: {box: [0.100, 0.706, 0.4]}, pose: [0.000, -0.625]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.595, 0.200]}, start: [0.130, -0.075]}   # bar
