# turned-slot_dev_010: orientation dev problem of `regrasp scenes --family turned-slot --set dev`.
# turned-slot seed 10: agent_radius=0.190 bar=0.914x0.127 aspect=7.197 slot=0.173x0.701 yaw=-0.146 room=3.490
# feasible by reference: reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 17310134 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.094 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 8.365 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 17310134 nodes expanded)
name: turned-slot_dev_010
bounds: [-1.895, -1.895, 1.895, 2.596]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [0.328, 0.987]
object: {name: bar, shape: {box: [0.914, 0.127, 0.100]}, start: [-0.320, -0.945, 0.146], mass: 0.3}
goal: {center: [0.222, 1.889], size: [0.173, 0.100]}
obstacles:
  - {shape: {box: [3.690, 0.100, 0.300]}, pose: [-0.000, -1.795]}
  - {shape: {box: [0.100, 3.490, 0.300]}, pose: [1.795, 0.000]}
  - {shape: {box: [0.100, 3.490, 0.300]}, pose: [-1.795, 0.000]}
  - {shape: {box: [1.537, 0.801, 0.300]}, pose: [1.077, 2.146]}
  - {shape: {box: [1.981, 0.801, 0.300]}, pose: [-0.855, 2.146]}
  - {shape: {box: [0.173, 0.100, 0.300]}, pose: [0.222, 2.496]}
