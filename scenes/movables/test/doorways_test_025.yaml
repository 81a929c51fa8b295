# doorways_test_025: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000025: agent_radius=0.100 doors=3 doorway=0.348 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_025
bounds: [-2.950, -0.900, 2.950, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [2.442, -0.659]
object: {name: target, shape: {cylinder: [0.096, 0.200]}, start: [2.481, -0.106]}
goal: {center: [-2.424, 0.269], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.712, 0.4]}, pose: [1.500, -0.544]}
  - {shape: {box: [0.100, 0.740, 0.4]}, pose: [1.500, 0.530]}
  - {shape: {box: [0.100, 0.363, 0.4]}, pose: [0.000, -0.719]}
  - {shape: {box: [0.100, 1.089, 0.4]}, pose: [0.000, 0.356]}
  - {shape: {box: [0.100, 0.733, 0.4]}, pose: [-1.500, -0.534]}
  - {shape: {box: [0.100, 0.719, 0.4]}, pose: [-1.500, 0.541]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.288, 0.200]}, start: [1.500, -0.014]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.548, 0.200]}, start: [0.130, -0.363]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.548, 0.200]}, start: [-1.630, 0.007]}   # bar
