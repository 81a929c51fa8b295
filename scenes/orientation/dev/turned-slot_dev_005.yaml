# turned-slot_dev_005: orientation dev problem of `regrasp scenes --family turned-slot --set dev`.
# turned-slot seed 5: agent_radius=0.200 bar=0.951x0.096 aspect=9.906 slot=0.140x0.704 yaw=0.911 room=3.208
# feasible by reference: reference: a way with grasp end+, 15 yaw step(s) of 2.5 deg (grid 0.020 m, 13736713 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.078 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 52.196 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 15 yaw step(s) of 2.5 deg (grid 0.020 m, 13736713 nodes expanded)
name: turned-slot_dev_005
bounds: [-1.754, -1.754, 1.754, 2.458]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.045, -0.311]
object: {name: bar, shape: {box: [0.951, 0.096, 0.100]}, start: [-0.786, -0.403, -0.911], mass: 0.3}
goal: {center: [0.434, 1.732], size: [0.140, 0.100]}
obstacles:
  - {shape: {box: [3.408, 0.100, 0.300]}, pose: [-0.000, -1.654]}
  - {shape: {box: [0.100, 3.208, 0.300]}, pose: [1.654, 0.000]}
  - {shape: {box: [0.100, 3.208, 0.300]}, pose: [-1.654, 0.000]}
  - {shape: {box: [1.200, 0.804, 0.300]}, pose: [1.104, 2.006]}
  - {shape: {box: [2.068, 0.804, 0.300]}, pose: [-0.670, 2.006]}
  - {shape: {box: [0.140, 0.100, 0.300]}, pose: [0.434, 2.358]}
