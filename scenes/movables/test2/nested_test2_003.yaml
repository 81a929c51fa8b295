# nested_test2_003: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000005: agent_radius=0.230 guards=1 doorway=0.598 guard=0.358
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.04, 0.52); guard1 to (-0.14, -1.00)
name: nested_test2_003
bounds: [-1.770, -1.359, 1.770, 1.359]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.354, 0.808]
object: {name: target, shape: {box: [0.392, 0.392, 0.200]}, start: [-1.347, -0.542]}
goal: {center: [0.902, -0.071], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.057, 0.4]}, pose: [0.200, 0.830]}
  - {shape: {box: [0.100, 1.063, 0.4]}, pose: [0.200, -0.828]}
movables:
  - {name: plug, shape: {box: [0.100, 0.538, 0.200]}, start: [0.200, 0.003]}   # bar
  - {name: guard1, shape: {box: [0.358, 0.358, 0.200]}, start: [-0.059, -0.525]}   # box
