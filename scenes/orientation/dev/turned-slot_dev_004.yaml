# turned-slot_dev_004: orientation dev problem of `regrasp scenes --family turned-slot --set dev`.
# turned-slot seed 4: agent_radius=0.130 bar=0.855x0.170 aspect=5.029 slot=0.210x0.693 yaw=-0.972 room=3.292
# feasible by reference: reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 16043390 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.115 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 55.691 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 16043390 nodes expanded)
name: turned-slot_dev_004
bounds: [-1.796, -1.796, 1.796, 2.489]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-0.155, 0.667]
object: {name: bar, shape: {box: [0.855, 0.170, 0.100]}, start: [0.191, -0.243, 0.972], mass: 0.3}
goal: {center: [-0.578, 1.811], size: [0.210, 0.100]}
obstacles:
  - {shape: {box: [3.492, 0.100, 0.300]}, pose: [-0.000, -1.696]}
  - {shape: {box: [0.100, 3.292, 0.300]}, pose: [1.696, 0.000]}
  - {shape: {box: [0.100, 3.292, 0.300]}, pose: [-1.696, 0.000]}
  - {shape: {box: [2.219, 0.793, 0.300]}, pose: [0.637, 2.043]}
  - {shape: {box: [1.063, 0.793, 0.300]}, pose: [-1.215, 2.043]}
  - {shape: {box: [0.210, 0.100, 0.300]}, pose: [-0.578, 2.389]}
