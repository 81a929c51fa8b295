# nested_test2_029: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000033: agent_radius=0.180 guards=2 doorway=0.477 guard=0.354
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.32, 0.29); guard1 to (-0.86, 1.02)
name: nested_test2_029
bounds: [-1.570, -1.199, 1.570, 1.199]
robot: robots/disc_agent_r180.urdf
agent_start: [1.234, 0.868]
object: {name: target, shape: {box: [0.279, 0.279, 0.200]}, start: [1.174, -0.515]}
goal: {center: [-0.950, -0.591], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [-0.200, 0.661]}
  - {shape: {box: [0.100, 0.845, 0.4]}, pose: [-0.200, -0.776]}
movables:
  - {name: plug, shape: {box: [0.100, 0.417, 0.200]}, start: [-0.200, -0.115]}   # bar
  - {name: guard1, shape: {box: [0.354, 0.354, 0.200]}, start: [0.057, -0.581]}   # box
  - {name: guard2, shape: {box: [0.354, 0.354, 0.200]}, start: [0.057, 0.351]}   # box
