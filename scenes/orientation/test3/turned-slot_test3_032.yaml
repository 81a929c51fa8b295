# turned-slot_test3_032: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000034: agent_radius=0.120 bar=0.620x0.067 aspect=9.254 slot=0.103x0.524 yaw=-0.042 room=2.608
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 10428971 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.064 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 2.406 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 10428971 nodes expanded)
name: turned-slot_test3_032
bounds: [-1.454, -1.454, 1.454, 1.978]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [0.043, 0.005]
object: {name: bar, shape: {box: [0.620, 0.067, 0.100]}, start: [0.236, -0.707, -0.042], mass: 0.3}
goal: {center: [0.131, 1.418], size: [0.103, 0.100]}
obstacles:
  - {shape: {box: [2.808, 0.100, 0.300]}, pose: [0.000, -1.354]}
  - {shape: {box: [0.100, 2.608, 0.300]}, pose: [-1.354, 0.000]}
  - {shape: {box: [0.100, 2.608, 0.300]}, pose: [1.354, 0.000]}
  - {shape: {box: [1.484, 0.624, 0.300]}, pose: [-0.662, 1.616]}
  - {shape: {box: [1.222, 0.624, 0.300]}, pose: [0.793, 1.616]}
  - {shape: {box: [0.103, 0.100, 0.300]}, pose: [0.131, 1.878]}
