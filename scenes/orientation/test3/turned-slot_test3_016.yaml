# turned-slot_test3_016: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000016: agent_radius=0.250 bar=0.773x0.089 aspect=8.685 slot=0.135x0.612 yaw=-0.762 room=3.030
# feasible by reference: reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 11909463 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 43.659 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 11909463 nodes expanded)
name: turned-slot_test3_016
bounds: [-1.665, -1.665, 1.665, 2.277]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [0.155, 1.204]
object: {name: bar, shape: {box: [0.773, 0.089, 0.100]}, start: [0.309, 0.076, 0.762], mass: 0.3}
goal: {center: [-0.026, 1.640], size: [0.135, 0.100]}
obstacles:
  - {shape: {box: [3.230, 0.100, 0.300]}, pose: [-0.000, -1.565]}
  - {shape: {box: [0.100, 3.030, 0.300]}, pose: [1.565, 0.000]}
  - {shape: {box: [0.100, 3.030, 0.300]}, pose: [-1.565, 0.000]}
  - {shape: {box: [1.574, 0.712, 0.300]}, pose: [0.828, 1.871]}
  - {shape: {box: [1.522, 0.712, 0.300]}, pose: [-0.854, 1.871]}
  - {shape: {box: [0.135, 0.100, 0.300]}, pose: [-0.026, 2.177]}
