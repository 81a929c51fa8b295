# nested_test2_013: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000016: agent_radius=0.140 guards=2 doorway=0.413 guard=0.373
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.70, -0.85); guard2 to (0.09, -0.62)
name: nested_test2_013
bounds: [-1.430, -1.087, 1.430, 1.087]
robot: robots/disc_agent_r140.urdf
agent_start: [1.123, 0.776]
object: {name: target, shape: {box: [0.227, 0.227, 0.200]}, start: [1.161, -0.234]}
goal: {center: [-0.681, 0.359], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.068, 0.4]}, pose: [-0.180, -0.553]}
  - {shape: {box: [0.100, 0.693, 0.4]}, pose: [-0.180, 0.740]}
movables:
  - {name: plug, shape: {box: [0.100, 0.353, 0.200]}, start: [-0.180, 0.188]}   # bar
  - {name: guard1, shape: {box: [0.373, 0.373, 0.200]}, start: [0.086, 0.631]}   # box
  - {name: guard2, shape: {box: [0.373, 0.373, 0.200]}, start: [0.086, -0.256]}   # box
