# turned-slot_test_028: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000031: agent_radius=0.200 bar=0.820x0.178 aspect=4.607 slot=0.228x0.679 yaw=0.303 room=2.890
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 9985856 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.119 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 17.361 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 9985856 nodes expanded)
name: turned-slot_test_028
bounds: [-1.595, -2.274, 1.595, 1.595]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.041, 1.157]
object: {name: bar, shape: {box: [0.820, 0.178, 0.100]}, start: [-0.764, -0.605, 0.303], mass: 0.3}
goal: {center: [0.264, -1.614], size: [0.228, 0.100]}
obstacles:
  - {shape: {box: [3.090, 0.100, 0.300]}, pose: [-0.000, 1.495]}
  - {shape: {box: [0.100, 2.890, 0.300]}, pose: [1.495, -0.000]}
  - {shape: {box: [0.100, 2.890, 0.300]}, pose: [-1.495, -0.000]}
  - {shape: {box: [1.167, 0.779, 0.300]}, pose: [0.962, -1.835]}
  - {shape: {box: [1.695, 0.779, 0.300]}, pose: [-0.698, -1.835]}
  - {shape: {box: [0.228, 0.100, 0.300]}, pose: [0.264, -2.174]}
