# turned-slot_test3_022: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000023: agent_radius=0.150 bar=0.820x0.115 aspect=7.130 slot=0.149x0.648 yaw=-0.561 room=3.160
# feasible by reference: reference: a way with grasp end+, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 14124309 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.088 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.143 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 14124309 nodes expanded)
name: turned-slot_test3_022
bounds: [-1.730, -2.378, 1.730, 1.730]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-1.168, -0.137]
object: {name: bar, shape: {box: [0.820, 0.115, 0.100]}, start: [-0.322, -0.713, -0.561], mass: 0.3}
goal: {center: [0.639, -1.718], size: [0.149, 0.100]}
obstacles:
  - {shape: {box: [3.360, 0.100, 0.300]}, pose: [-0.000, 1.630]}
  - {shape: {box: [0.100, 3.160, 0.300]}, pose: [1.630, -0.000]}
  - {shape: {box: [0.100, 3.160, 0.300]}, pose: [-1.630, -0.000]}
  - {shape: {box: [0.967, 0.748, 0.300]}, pose: [1.197, -1.954]}
  - {shape: {box: [2.245, 0.748, 0.300]}, pose: [-0.558, -1.954]}
  - {shape: {box: [0.149, 0.100, 0.300]}, pose: [0.639, -2.278]}
