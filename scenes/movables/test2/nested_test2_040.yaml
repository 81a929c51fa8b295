# nested_test2_040: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000044: agent_radius=0.220 guards=1 doorway=0.589 guard=0.267
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.24, 0.35)
name: nested_test2_040
bounds: [-1.730, -1.335, 1.730, 1.335]
robot: robots/disc_agent_r220.urdf
agent_start: [1.237, -0.074]
object: {name: target, shape: {cylinder: [0.188, 0.200]}, start: [1.204, -0.718]}
goal: {center: [-0.835, -0.419], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.913, 0.4]}, pose: [-0.200, -0.878]}
  - {shape: {box: [0.100, 1.167, 0.4]}, pose: [-0.200, 0.751]}
movables:
  - {name: plug, shape: {box: [0.100, 0.529, 0.200]}, start: [-0.200, -0.127]}   # bar
  - {name: guard1, shape: {box: [0.267, 0.267, 0.200]}, start: [0.013, 0.351]}   # box
