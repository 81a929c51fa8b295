# nested_test2_021: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000025: agent_radius=0.170 guards=2 doorway=0.444 guard=0.273
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.24, -0.35); guard2 to (-1.34, 0.98)
name: nested_test2_021
bounds: [-1.530, -1.162, 1.530, 1.162]
robot: robots/disc_agent_r170.urdf
agent_start: [1.223, -0.398]
object: {name: target, shape: {box: [0.267, 0.267, 0.200]}, start: [1.123, 0.718]}
goal: {center: [-0.944, -0.629], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.927, 0.4]}, pose: [-0.200, 0.698]}
  - {shape: {box: [0.100, 0.953, 0.4]}, pose: [-0.200, -0.686]}
movables:
  - {name: plug, shape: {box: [0.100, 0.384, 0.200]}, start: [-0.200, 0.013]}   # bar
  - {name: guard1, shape: {box: [0.273, 0.273, 0.200]}, start: [0.017, -0.396]}   # box
  - {name: guard2, shape: {box: [0.273, 0.273, 0.200]}, start: [0.017, 0.422]}   # box
