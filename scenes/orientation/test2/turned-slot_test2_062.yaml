# turned-slot_test2_062: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000071: agent_radius=0.250 bar=0.700x0.135 aspect=5.185 slot=0.189x0.598 yaw=-0.555 room=3.020
# feasible by reference: reference: a way with grasp end+, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 12065125 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.098 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 31.799 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 12065125 nodes expanded)
name: turned-slot_test2_062
bounds: [-1.660, -1.660, 1.660, 2.258]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.063, 1.120]
object: {name: bar, shape: {box: [0.700, 0.135, 0.100]}, start: [0.043, -0.660, 0.555], mass: 0.3}
goal: {center: [0.684, 1.658], size: [0.189, 0.100]}
obstacles:
  - {shape: {box: [3.220, 0.100, 0.300]}, pose: [-0.000, -1.560]}
  - {shape: {box: [0.100, 3.020, 0.300]}, pose: [1.560, 0.000]}
  - {shape: {box: [0.100, 3.020, 0.300]}, pose: [-1.560, 0.000]}
  - {shape: {box: [0.832, 0.698, 0.300]}, pose: [1.194, 1.859]}
  - {shape: {box: [2.200, 0.698, 0.300]}, pose: [-0.510, 1.859]}
  - {shape: {box: [0.189, 0.100, 0.300]}, pose: [0.684, 2.158]}
