# nested_test_015: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000015: agent_radius=0.200 guards=1 doorway=0.552 guard=0.326
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.04, -0.47)
name: nested_test_015
bounds: [-1.650, -1.276, 1.650, 1.276]
robot: robots/disc_agent_r200.urdf
agent_start: [1.282, -0.627]
object: {name: target, shape: {box: [0.393, 0.393, 0.200]}, start: [1.262, 0.030]}
goal: {center: [-1.029, -0.198], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.127, 0.4]}, pose: [-0.200, -0.713]}
  - {shape: {box: [0.100, 0.873, 0.4]}, pose: [-0.200, 0.839]}
movables:
  - {name: plug, shape: {box: [0.100, 0.492, 0.200]}, start: [-0.200, 0.127]}   # bar
  - {name: guard1, shape: {box: [0.326, 0.326, 0.200]}, start: [0.043, 0.616]}   # box
