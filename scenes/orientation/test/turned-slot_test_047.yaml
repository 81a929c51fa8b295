# turned-slot_test_047: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000053: agent_radius=0.220 bar=0.623x0.093 aspect=6.699 slot=0.141x0.539 yaw=-1.117 room=2.684
# feasible by reference: reference: a way with grasp end+, 62 yaw step(s) of 2.5 deg (grid 0.020 m, 5462089 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.077 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.999 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 62 yaw step(s) of 2.5 deg (grid 0.020 m, 5462089 nodes expanded)
name: turned-slot_test_047
bounds: [-1.492, -1.492, 1.492, 2.031]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [0.265, -0.448]
object: {name: bar, shape: {box: [0.623, 0.093, 0.100]}, start: [-1.009, 0.061, 1.117], mass: 0.3}
goal: {center: [0.637, 1.469], size: [0.141, 0.100]}
obstacles:
  - {shape: {box: [2.884, 0.100, 0.300]}, pose: [-0.000, -1.392]}
  - {shape: {box: [0.100, 2.684, 0.300]}, pose: [1.392, 0.000]}
  - {shape: {box: [0.100, 2.684, 0.300]}, pose: [-1.392, 0.000]}
  - {shape: {box: [0.735, 0.639, 0.300]}, pose: [1.075, 1.662]}
  - {shape: {box: [2.009, 0.639, 0.300]}, pose: [-0.438, 1.662]}
  - {shape: {box: [0.141, 0.100, 0.300]}, pose: [0.637, 1.931]}
