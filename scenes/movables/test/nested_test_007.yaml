# nested_test_007: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000007: agent_radius=0.160 guards=1 doorway=0.457 guard=0.306
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.56, 0.11)
name: nested_test_007
bounds: [-1.490, -1.149, 1.490, 1.149]
robot: robots/disc_agent_r160.urdf
agent_start: [1.188, 0.696]
object: {name: target, shape: {box: [0.231, 0.231, 0.200]}, start: [1.188, -0.306]}
goal: {center: [-1.000, 0.628], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.991, 0.4]}, pose: [-0.200, -0.653]}
  - {shape: {box: [0.100, 0.849, 0.4]}, pose: [-0.200, 0.724]}
movables:
  - {name: plug, shape: {box: [0.100, 0.397, 0.200]}, start: [-0.200, 0.071]}   # bar
  - {name: guard1, shape: {box: [0.306, 0.306, 0.200]}, start: [0.033, 0.503]}   # box
