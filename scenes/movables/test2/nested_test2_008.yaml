# nested_test2_008: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000011: agent_radius=0.200 guards=1 doorway=0.530 guard=0.367
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.04, -0.62); guard1 to (0.10, 0.88)
name: nested_test2_008
bounds: [-1.650, -1.265, 1.650, 1.265]
robot: robots/disc_agent_r200.urdf
agent_start: [1.303, -0.919]
object: {name: target, shape: {box: [0.314, 0.314, 0.200]}, start: [1.272, 0.440]}
goal: {center: [-0.717, 0.597], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.819, 0.4]}, pose: [-0.200, -0.855]}
  - {shape: {box: [0.100, 1.181, 0.4]}, pose: [-0.200, 0.675]}
movables:
  - {name: plug, shape: {box: [0.100, 0.470, 0.200]}, start: [-0.200, -0.181]}   # bar
  - {name: guard1, shape: {box: [0.367, 0.367, 0.200]}, start: [0.063, 0.318]}   # box
