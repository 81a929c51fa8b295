# nested_test2_009: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000012: agent_radius=0.210 guards=2 doorway=0.551 guard=0.253
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.24, 0.40); guard1 to (-0.13, 1.02)
name: nested_test2_009
bounds: [-1.690, -1.296, 1.690, 1.296]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.285, 0.208]
object: {name: target, shape: {box: [0.364, 0.364, 0.200]}, start: [-1.285, -0.937]}
goal: {center: [0.873, 0.155], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.063, 0.4]}, pose: [0.200, 0.764]}
  - {shape: {box: [0.100, 0.977, 0.4]}, pose: [0.200, -0.807]}
movables:
  - {name: plug, shape: {box: [0.100, 0.491, 0.200]}, start: [0.200, -0.043]}   # bar
  - {name: guard1, shape: {box: [0.253, 0.253, 0.200]}, start: [-0.006, -0.495]}   # box
  - {name: guard2, shape: {box: [0.253, 0.253, 0.200]}, start: [-0.006, 0.409]}   # box
