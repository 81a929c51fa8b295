# nested_test_032: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000032: agent_radius=0.190 guards=1 doorway=0.495 guard=0.374
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.60, -0.14)
name: nested_test_032
bounds: [-1.610, -1.228, 1.610, 1.228]
robot: robots/disc_agent_r190.urdf
agent_start: [1.222, -0.446]
object: {name: target, shape: {cylinder: [0.117, 0.200]}, start: [1.285, 0.418]}
goal: {center: [-1.063, -0.103], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.115, 0.4]}, pose: [-0.200, 0.670]}
  - {shape: {box: [0.100, 0.845, 0.4]}, pose: [-0.200, -0.805]}
movables:
  - {name: plug, shape: {box: [0.100, 0.435, 0.200]}, start: [-0.200, -0.135]}   # bar
  - {name: guard1, shape: {box: [0.374, 0.374, 0.200]}, start: [0.067, -0.621]}   # box
