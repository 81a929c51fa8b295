# turned-slot_test_004: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000004: agent_radius=0.200 bar=0.788x0.097 aspect=8.124 slot=0.153x0.623 yaw=0.770 room=2.884
# feasible by reference: reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 11250594 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 44.118 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 11250594 nodes expanded)
name: turned-slot_test_004
bounds: [-1.592, -2.215, 1.592, 1.592]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.527, -1.126]
object: {name: bar, shape: {box: [0.788, 0.097, 0.100]}, start: [-0.683, 0.900, -0.770], mass: 0.3}
goal: {center: [-0.325, -1.571], size: [0.153, 0.100]}
obstacles:
  - {shape: {box: [3.084, 0.100, 0.300]}, pose: [0.000, 1.492]}
  - {shape: {box: [0.100, 2.884, 0.300]}, pose: [-1.492, -0.000]}
  - {shape: {box: [0.100, 2.884, 0.300]}, pose: [1.492, -0.000]}
  - {shape: {box: [1.141, 0.723, 0.300]}, pose: [-0.972, -1.804]}
  - {shape: {box: [1.791, 0.723, 0.300]}, pose: [0.647, -1.804]}
  - {shape: {box: [0.153, 0.100, 0.300]}, pose: [-0.325, -2.115]}
