# doorways_test2_019: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000019: agent_radius=0.200 doors=4 doorway=0.555 room=1.800x2.355
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_019
bounds: [-4.700, -1.178, 4.700, 1.178]
robot: robots/disc_agent_r200.urdf
agent_start: [-4.157, -0.635]
object: {name: target, shape: {cylinder: [0.189, 0.200]}, start: [-4.096, 0.429]}
goal: {center: [3.422, 0.424], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.391, 0.4]}, pose: [-2.850, -0.482]}
  - {shape: {box: [0.100, 0.408, 0.4]}, pose: [-2.850, 0.973]}
  - {shape: {box: [0.100, 0.613, 0.4]}, pose: [-0.950, -0.871]}
  - {shape: {box: [0.100, 1.188, 0.4]}, pose: [-0.950, 0.584]}
  - {shape: {box: [0.100, 1.206, 0.4]}, pose: [0.950, -0.574]}
  - {shape: {box: [0.100, 0.593, 0.4]}, pose: [0.950, 0.881]}
  - {shape: {box: [0.100, 1.200, 0.4]}, pose: [2.850, -0.577]}
  - {shape: {box: [0.100, 0.599, 0.4]}, pose: [2.850, 0.878]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.755, 0.200]}, start: [-2.720, 0.492]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.495, 0.200]}, start: [-0.950, -0.288]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.755, 0.200]}, start: [1.080, 0.307]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.755, 0.200]}, start: [2.980, 0.301]}   # bar
