# doorways_test_021: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000021: agent_radius=0.120 doors=4 doorway=0.391 room=1.480x1.871
# INFEASIBLE by construction: plug3 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_021
bounds: [-4.020, -0.936, 4.020, 0.936]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.529, -0.171]
object: {name: target, shape: {cylinder: [0.104, 0.200]}, start: [-3.576, 0.661]}
goal: {center: [3.348, -0.460], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.369, 0.4]}, pose: [-2.490, 0.751]}
  - {shape: {box: [0.100, 1.111, 0.4]}, pose: [-2.490, -0.380]}
  - {shape: {box: [0.100, 0.944, 0.4]}, pose: [-0.910, 0.463]}
  - {shape: {box: [0.100, 0.536, 0.4]}, pose: [-0.910, -0.668]}
  - {shape: {box: [0.340, 0.958, 0.4]}, pose: [0.790, 0.457]}
  - {shape: {box: [0.340, 0.422, 0.4]}, pose: [0.790, -0.724]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.655, -0.047]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.925, -0.047]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.655, -0.488]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.925, -0.488]}
  - {shape: {box: [0.100, 0.456, 0.4]}, pose: [2.490, 0.708]}
  - {shape: {box: [0.100, 1.024, 0.4]}, pose: [2.490, -0.423]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.591, 0.200]}, start: [-2.360, 0.371]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.591, 0.200]}, start: [-0.780, -0.204]}   # bar
  - {name: plug3, shape: {box: [0.196, 0.487, 0.200]}, start: [0.790, -0.268]}   # box
  - {name: plug4, shape: {box: [0.100, 0.591, 0.200]}, start: [2.360, 0.285]}   # bar
