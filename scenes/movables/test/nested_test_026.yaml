# nested_test_026: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000026: agent_radius=0.220 guards=2 doorway=0.600 guard=0.322
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.28, -0.54); guard1 to (0.04, 1.09)
name: nested_test_026
bounds: [-1.730, -1.340, 1.730, 1.340]
robot: robots/disc_agent_r220.urdf
agent_start: [1.256, -0.728]
object: {name: target, shape: {cylinder: [0.149, 0.200]}, start: [1.260, 0.672]}
goal: {center: [-0.887, 0.701], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.901, 0.4]}, pose: [-0.200, -0.890]}
  - {shape: {box: [0.100, 1.179, 0.4]}, pose: [-0.200, 0.751]}
movables:
  - {name: plug, shape: {box: [0.100, 0.540, 0.200]}, start: [-0.200, -0.139]}   # bar
  - {name: guard1, shape: {box: [0.322, 0.322, 0.200]}, start: [0.041, 0.372]}   # box
  - {name: guard2, shape: {box: [0.322, 0.322, 0.200]}, start: [0.041, -0.650]}   # box
