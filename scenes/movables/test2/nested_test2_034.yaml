# nested_test2_034: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000038: agent_radius=0.170 guards=1 doorway=0.485 guard=0.372
# feasible by reference: reference: 1 blocker(s) parked; plug to (1.08, -0.92)
name: nested_test2_034
bounds: [-1.530, -1.183, 1.530, 1.183]
robot: robots/disc_agent_r170.urdf
agent_start: [1.159, 0.882]
object: {name: target, shape: {cylinder: [0.160, 0.200]}, start: [1.187, 0.291]}
goal: {center: [-0.733, 0.494], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.056, 0.4]}, pose: [-0.200, 0.655]}
  - {shape: {box: [0.100, 0.825, 0.4]}, pose: [-0.200, -0.770]}
movables:
  - {name: plug, shape: {box: [0.100, 0.425, 0.200]}, start: [-0.200, -0.115]}   # bar
  - {name: guard1, shape: {box: [0.372, 0.372, 0.200]}, start: [0.066, -0.594]}   # box
