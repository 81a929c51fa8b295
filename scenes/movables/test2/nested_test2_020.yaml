# nested_test2_020: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000024: agent_radius=0.170 guards=2 doorway=0.495 guard=0.317
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.28, 0.49); guard1 to (-0.08, -1.01)
name: nested_test2_020
bounds: [-1.530, -1.188, 1.530, 1.188]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.174, 0.515]
object: {name: target, shape: {cylinder: [0.124, 0.200]}, start: [-1.133, 0.016]}
goal: {center: [0.976, -0.290], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.811, 0.4]}, pose: [0.200, 0.782]}
  - {shape: {box: [0.100, 1.069, 0.4]}, pose: [0.200, -0.653]}
movables:
  - {name: plug, shape: {box: [0.100, 0.435, 0.200]}, start: [0.200, 0.129]}   # bar
  - {name: guard1, shape: {box: [0.317, 0.317, 0.200]}, start: [-0.039, -0.327]}   # box
  - {name: guard2, shape: {box: [0.317, 0.317, 0.200]}, start: [-0.039, 0.585]}   # box
