# nested_test_014: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000014: agent_radius=0.220 guards=2 doorway=0.544 guard=0.300
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.28, 0.42); guard2 to (0.03, -0.65)
name: nested_test_014
bounds: [-1.730, -1.312, 1.730, 1.312]
robot: robots/disc_agent_r220.urdf
agent_start: [1.243, 0.659]
object: {name: target, shape: {cylinder: [0.157, 0.200]}, start: [1.279, -0.244]}
goal: {center: [-0.876, 0.631], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.024, 0.4]}, pose: [-0.200, -0.800]}
  - {shape: {box: [0.100, 1.056, 0.4]}, pose: [-0.200, 0.784]}
movables:
  - {name: plug, shape: {box: [0.100, 0.484, 0.200]}, start: [-0.200, -0.016]}   # bar
  - {name: guard1, shape: {box: [0.300, 0.300, 0.200]}, start: [0.030, 0.456]}   # box
  - {name: guard2, shape: {box: [0.300, 0.300, 0.200]}, start: [0.030, -0.488]}   # box
