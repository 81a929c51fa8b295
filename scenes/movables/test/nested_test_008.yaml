# nested_test_008: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000008: agent_radius=0.210 guards=2 doorway=0.560 guard=0.273
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.24, -0.23); guard1 to (0.90, -0.92)
name: nested_test_008
bounds: [-1.690, -1.300, 1.690, 1.300]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.327, -0.462]
object: {name: target, shape: {cylinder: [0.126, 0.200]}, start: [-1.309, 0.741]}
goal: {center: [0.983, 0.646], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.192, 0.4]}, pose: [0.200, -0.704]}
  - {shape: {box: [0.100, 0.848, 0.4]}, pose: [0.200, 0.876]}
movables:
  - {name: plug, shape: {box: [0.100, 0.500, 0.200]}, start: [0.200, 0.172]}   # bar
  - {name: guard1, shape: {box: [0.273, 0.273, 0.200]}, start: [-0.016, 0.639]}   # box
  - {name: guard2, shape: {box: [0.273, 0.273, 0.200]}, start: [-0.016, -0.295]}   # box
