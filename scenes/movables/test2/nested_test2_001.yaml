# nested_test2_001: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000002: agent_radius=0.150 guards=1 doorway=0.447 guard=0.335
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.68, 0.90)
name: nested_test2_001
bounds: [-1.450, -1.124, 1.450, 1.124]
robot: robots/disc_agent_r150.urdf
agent_start: [1.166, 0.258]
object: {name: target, shape: {box: [0.207, 0.207, 0.200]}, start: [1.142, -0.374]}
goal: {center: [-0.980, -0.042], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.724, 0.4]}, pose: [-0.200, -0.761]}
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [-0.200, 0.586]}
movables:
  - {name: plug, shape: {box: [0.100, 0.387, 0.200]}, start: [-0.200, -0.176]}   # bar
  - {name: guard1, shape: {box: [0.335, 0.335, 0.200]}, start: [0.047, 0.266]}   # box
