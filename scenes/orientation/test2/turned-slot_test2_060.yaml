# turned-slot_test2_060: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000068: agent_radius=0.250 bar=1.027x0.213 aspect=4.822 slot=0.257x0.801 yaw=-0.792 room=3.460
# feasible by reference: reference: a way with grasp end+, 18 yaw step(s) of 2.5 deg (grid 0.020 m, 13780903 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.137 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.378 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 18 yaw step(s) of 2.5 deg (grid 0.020 m, 13780903 nodes expanded)
name: turned-slot_test2_060
bounds: [-1.880, -2.681, 1.880, 1.880]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.688, 0.820]
object: {name: bar, shape: {box: [1.027, 0.213, 0.100]}, start: [-0.658, -0.758, 0.792], mass: 0.3}
goal: {center: [0.131, -1.917], size: [0.257, 0.100]}
obstacles:
  - {shape: {box: [3.660, 0.100, 0.300]}, pose: [0.000, 1.780]}
  - {shape: {box: [0.100, 3.460, 0.300]}, pose: [-1.780, -0.000]}
  - {shape: {box: [0.100, 3.460, 0.300]}, pose: [1.780, -0.000]}
  - {shape: {box: [1.833, 0.901, 0.300]}, pose: [-0.914, -2.181]}
  - {shape: {box: [1.571, 0.901, 0.300]}, pose: [1.045, -2.181]}
  - {shape: {box: [0.257, 0.100, 0.300]}, pose: [0.131, -2.581]}
