# nested_test2_032: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000036: agent_radius=0.140 guards=2 doorway=0.402 guard=0.260
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.26, -0.88); guard2 to (0.47, -0.90)
name: nested_test2_032
bounds: [-1.430, -1.081, 1.430, 1.081]
robot: robots/disc_agent_r140.urdf
agent_start: [1.008, -0.069]
object: {name: target, shape: {box: [0.253, 0.253, 0.200]}, start: [1.064, 0.343]}
goal: {center: [-0.688, -0.019], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.843, 0.4]}, pose: [-0.180, 0.660]}
  - {shape: {box: [0.100, 0.917, 0.4]}, pose: [-0.180, -0.623]}
movables:
  - {name: plug, shape: {box: [0.100, 0.342, 0.200]}, start: [-0.180, 0.037]}   # bar
  - {name: guard1, shape: {box: [0.260, 0.260, 0.200]}, start: [0.030, -0.344]}   # box
  - {name: guard2, shape: {box: [0.260, 0.260, 0.200]}, start: [0.030, 0.418]}   # box
