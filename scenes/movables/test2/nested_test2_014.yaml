# nested_test2_014: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000017: agent_radius=0.250 guards=1 doorway=0.605 guard=0.369
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.36, 0.64)
name: nested_test2_014
bounds: [-1.850, -1.403, 1.850, 1.403]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.479, 0.448]
object: {name: target, shape: {box: [0.361, 0.361, 0.200]}, start: [-1.462, -0.813]}
goal: {center: [0.828, 0.464], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.264, 0.4]}, pose: [0.200, -0.771]}
  - {shape: {box: [0.100, 0.937, 0.4]}, pose: [0.200, 0.934]}
movables:
  - {name: plug, shape: {box: [0.100, 0.545, 0.200]}, start: [0.200, 0.163]}   # bar
  - {name: guard1, shape: {box: [0.369, 0.369, 0.200]}, start: [-0.064, 0.701]}   # box
