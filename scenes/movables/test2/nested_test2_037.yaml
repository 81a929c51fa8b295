# nested_test2_037: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000041: agent_radius=0.220 guards=2 doorway=0.565 guard=0.316
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.28, 0.34); guard1 to (-0.04, -0.83)
name: nested_test2_037
bounds: [-1.730, -1.323, 1.730, 1.323]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.372, 0.972]
object: {name: target, shape: {cylinder: [0.149, 0.200]}, start: [-1.252, -0.409]}
goal: {center: [0.805, 0.625], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.101, 0.4]}, pose: [0.200, 0.772]}
  - {shape: {box: [0.100, 0.979, 0.4]}, pose: [0.200, -0.833]}
movables:
  - {name: plug, shape: {box: [0.100, 0.505, 0.200]}, start: [0.200, -0.061]}   # bar
  - {name: guard1, shape: {box: [0.316, 0.316, 0.200]}, start: [-0.038, -0.552]}   # box
  - {name: guard2, shape: {box: [0.316, 0.316, 0.200]}, start: [-0.038, 0.430]}   # box
