# nested_test2_005: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000007: agent_radius=0.110 guards=1 doorway=0.352 guard=0.374
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.52, -0.72)
name: nested_test2_005
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.060, -0.302]
object: {name: target, shape: {box: [0.159, 0.159, 0.200]}, start: [-1.101, 0.550]}
goal: {center: [0.676, 0.094], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.745, 0.4]}, pose: [0.120, 0.628]}
  - {shape: {box: [0.100, 0.903, 0.4]}, pose: [0.120, -0.549]}
movables:
  - {name: plug, shape: {box: [0.100, 0.292, 0.200]}, start: [0.120, 0.079]}   # bar
  - {name: guard1, shape: {box: [0.374, 0.374, 0.200]}, start: [-0.147, -0.334]}   # box
