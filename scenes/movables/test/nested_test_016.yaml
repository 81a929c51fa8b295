# nested_test_016: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000016: agent_radius=0.160 guards=1 doorway=0.421 guard=0.275
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.04, -0.36); guard1 to (-0.06, 0.76)
name: nested_test_016
bounds: [-1.490, -1.131, 1.490, 1.131]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.072, -0.802]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [-1.076, 0.416]}
goal: {center: [0.985, -0.169], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.924, 0.4]}, pose: [0.200, -0.668]}
  - {shape: {box: [0.100, 0.916, 0.4]}, pose: [0.200, 0.673]}
movables:
  - {name: plug, shape: {box: [0.100, 0.361, 0.200]}, start: [0.200, 0.004]}   # bar
  - {name: guard1, shape: {box: [0.275, 0.275, 0.200]}, start: [-0.017, 0.402]}   # box
