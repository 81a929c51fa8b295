# nested_dev_002: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 2: agent_radius=0.110 guards=1 doorway=0.340 guard=0.272
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.52, -0.63)
name: nested_dev_002
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.114, -0.150]
object: {name: target, shape: {cylinder: [0.086, 0.200]}, start: [-1.131, 0.191]}
goal: {center: [0.646, 0.429], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.697, 0.4]}, pose: [0.120, 0.652]}
  - {shape: {box: [0.100, 0.963, 0.4]}, pose: [0.120, -0.519]}
movables:
  - {name: plug, shape: {box: [0.100, 0.280, 0.200]}, start: [0.120, 0.133]}   # bar
  - {name: guard1, shape: {box: [0.272, 0.272, 0.200]}, start: [-0.096, -0.223]}   # box
