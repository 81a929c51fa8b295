# turned-slot_test2_014: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000016: agent_radius=0.240 bar=0.707x0.133 aspect=5.316 slot=0.183x0.601 yaw=0.258 room=2.742
# feasible by reference: reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 9172564 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.097 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 14.782 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 9172564 nodes expanded)
name: turned-slot_test2_014
bounds: [-1.521, -1.521, 1.521, 2.122]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.727, 0.819]
object: {name: bar, shape: {box: [0.707, 0.133, 0.100]}, start: [0.007, -0.215, -0.258], mass: 0.3}
goal: {center: [0.458, 1.518], size: [0.183, 0.100]}
obstacles:
  - {shape: {box: [2.942, 0.100, 0.300]}, pose: [-0.000, -1.421]}
  - {shape: {box: [0.100, 2.742, 0.300]}, pose: [1.421, 0.000]}
  - {shape: {box: [0.100, 2.742, 0.300]}, pose: [-1.421, 0.000]}
  - {shape: {box: [0.922, 0.701, 0.300]}, pose: [1.010, 1.722]}
  - {shape: {box: [1.838, 0.701, 0.300]}, pose: [-0.552, 1.722]}
  - {shape: {box: [0.183, 0.100, 0.300]}, pose: [0.458, 2.022]}
