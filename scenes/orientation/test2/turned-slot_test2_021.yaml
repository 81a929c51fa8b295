# turned-slot_test2_021: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000023: agent_radius=0.150 bar=0.666x0.082 aspect=8.122 slot=0.140x0.554 yaw=-0.373 room=2.538
# feasible by reference: reference: a way with grasp end+, 44 yaw step(s) of 2.5 deg (grid 0.020 m, 9111779 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.071 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.371 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 44 yaw step(s) of 2.5 deg (grid 0.020 m, 9111779 nodes expanded)
name: turned-slot_test2_021
bounds: [-1.419, -1.419, 1.419, 1.973]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [0.627, -0.806]
object: {name: bar, shape: {box: [0.666, 0.082, 0.100]}, start: [-0.411, -0.357, 0.373], mass: 0.3}
goal: {center: [0.317, 1.390], size: [0.140, 0.100]}
obstacles:
  - {shape: {box: [2.738, 0.100, 0.300]}, pose: [-0.000, -1.319]}
  - {shape: {box: [0.100, 2.538, 0.300]}, pose: [1.319, 0.000]}
  - {shape: {box: [0.100, 2.538, 0.300]}, pose: [-1.319, 0.000]}
  - {shape: {box: [0.982, 0.654, 0.300]}, pose: [0.878, 1.596]}
  - {shape: {box: [1.616, 0.654, 0.300]}, pose: [-0.561, 1.596]}
  - {shape: {box: [0.140, 0.100, 0.300]}, pose: [0.317, 1.873]}
