# turned-slot_dev_006: orientation dev problem of `regrasp scenes --family turned-slot --set dev`.
# turned-slot seed 6: agent_radius=0.120 bar=0.613x0.103 aspect=5.951 slot=0.149x0.538 yaw=-0.372 room=2.716
# feasible by reference: reference: a way with grasp end+, 44 yaw step(s) of 2.5 deg (grid 0.020 m, 10547344 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.314 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 44 yaw step(s) of 2.5 deg (grid 0.020 m, 10547344 nodes expanded)
name: turned-slot_dev_006
bounds: [-1.508, -1.508, 1.508, 2.046]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-0.903, -0.959]
object: {name: bar, shape: {box: [0.613, 0.103, 0.100]}, start: [-0.699, 0.635, 0.372], mass: 0.3}
goal: {center: [-0.357, 1.489], size: [0.149, 0.100]}
obstacles:
  - {shape: {box: [2.916, 0.100, 0.300]}, pose: [-0.000, -1.408]}
  - {shape: {box: [0.100, 2.716, 0.300]}, pose: [1.408, 0.000]}
  - {shape: {box: [0.100, 2.716, 0.300]}, pose: [-1.408, 0.000]}
  - {shape: {box: [1.741, 0.638, 0.300]}, pose: [0.588, 1.677]}
  - {shape: {box: [1.027, 0.638, 0.300]}, pose: [-0.945, 1.677]}
  - {shape: {box: [0.149, 0.100, 0.300]}, pose: [-0.357, 1.946]}
