# nested_test_028: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000028: agent_radius=0.230 guards=2 doorway=0.614 guard=0.304
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.28, 0.44); guard2 to (1.27, -0.39)
name: nested_test_028
bounds: [-1.770, -1.367, 1.770, 1.367]
robot: robots/disc_agent_r230.urdf
agent_start: [1.291, 0.514]
object: {name: target, shape: {cylinder: [0.204, 0.200]}, start: [1.322, -0.784]}
goal: {center: [-1.156, 0.363], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.982, 0.4]}, pose: [-0.200, -0.876]}
  - {shape: {box: [0.100, 1.138, 0.4]}, pose: [-0.200, 0.798]}
movables:
  - {name: plug, shape: {box: [0.100, 0.554, 0.200]}, start: [-0.200, -0.078]}   # bar
  - {name: guard1, shape: {box: [0.304, 0.304, 0.200]}, start: [0.032, 0.431]}   # box
  - {name: guard2, shape: {box: [0.304, 0.304, 0.200]}, start: [0.032, -0.587]}   # box
