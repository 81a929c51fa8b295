# nested_dev_004: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 4: agent_radius=0.140 guards=2 doorway=0.431 guard=0.382
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.50, -0.16); guard1 to (0.09, -0.90)
name: nested_dev_004
bounds: [-1.430, -1.096, 1.430, 1.096]
robot: robots/disc_agent_r140.urdf
agent_start: [1.109, 0.572]
object: {name: target, shape: {box: [0.189, 0.189, 0.200]}, start: [1.140, -0.534]}
goal: {center: [-0.859, 0.462], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.037, 0.4]}, pose: [-0.180, 0.577]}
  - {shape: {box: [0.100, 0.722, 0.4]}, pose: [-0.180, -0.734]}
movables:
  - {name: plug, shape: {box: [0.100, 0.371, 0.200]}, start: [-0.180, -0.157]}   # bar
  - {name: guard1, shape: {box: [0.382, 0.382, 0.200]}, start: [0.091, -0.615]}   # box
  - {name: guard2, shape: {box: [0.382, 0.382, 0.200]}, start: [0.091, 0.299]}   # box
