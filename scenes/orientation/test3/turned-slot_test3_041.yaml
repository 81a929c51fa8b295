# turned-slot_test3_041: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000044: agent_radius=0.150 bar=0.973x0.127 aspect=7.661 slot=0.167x0.731 yaw=-0.529 room=2.984
# feasible by reference: reference: a way with grasp end+, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 11183533 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.309 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 11183533 nodes expanded)
name: turned-slot_test3_041
bounds: [-1.642, -2.373, 1.642, 1.642]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [0.496, 0.497]
object: {name: bar, shape: {box: [0.973, 0.127, 0.100]}, start: [-0.497, -0.367, 0.529], mass: 0.3}
goal: {center: [-0.504, -1.636], size: [0.167, 0.100]}
obstacles:
  - {shape: {box: [3.184, 0.100, 0.300]}, pose: [0.000, 1.542]}
  - {shape: {box: [0.100, 2.984, 0.300]}, pose: [-1.542, -0.000]}
  - {shape: {box: [0.100, 2.984, 0.300]}, pose: [1.542, -0.000]}
  - {shape: {box: [1.005, 0.831, 0.300]}, pose: [-1.090, -1.908]}
  - {shape: {box: [2.013, 0.831, 0.300]}, pose: [0.586, -1.908]}
  - {shape: {box: [0.167, 0.100, 0.300]}, pose: [-0.504, -2.273]}
