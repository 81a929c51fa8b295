# nested_test_009: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000009: agent_radius=0.230 guards=2 doorway=0.606 guard=0.309
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.28, 0.47); guard1 to (0.52, 0.36)
name: nested_test_009
bounds: [-1.770, -1.363, 1.770, 1.363]
robot: robots/disc_agent_r230.urdf
agent_start: [1.317, 0.067]
object: {name: target, shape: {cylinder: [0.161, 0.200]}, start: [1.377, -0.760]}
goal: {center: [-1.179, -0.757], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.030, 0.4]}, pose: [-0.200, 0.848]}
  - {shape: {box: [0.100, 1.090, 0.4]}, pose: [-0.200, -0.818]}
movables:
  - {name: plug, shape: {box: [0.100, 0.546, 0.200]}, start: [-0.200, 0.030]}   # bar
  - {name: guard1, shape: {box: [0.309, 0.309, 0.200]}, start: [0.035, -0.478]}   # box
  - {name: guard2, shape: {box: [0.309, 0.309, 0.200]}, start: [0.035, 0.537]}   # box
