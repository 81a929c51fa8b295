# doorways_test2_011: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000011: agent_radius=0.230 doors=1 doorway=0.596 room=1.920x2.516
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_011
bounds: [-1.970, -1.258, 1.970, 1.258]
robot: robots/disc_agent_r230.urdf
agent_start: [1.366, -0.001]
object: {name: target, shape: {cylinder: [0.145, 0.200]}, start: [1.447, -0.575]}
goal: {center: [-0.512, -0.408], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.947, 0.4]}, pose: [0.000, -0.785]}
  - {shape: {box: [0.100, 0.973, 0.4]}, pose: [0.000, 0.772]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.796, 0.200]}, start: [0.130, -0.013]}   # bar
