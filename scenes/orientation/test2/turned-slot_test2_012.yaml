# turned-slot_test2_012: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000014: agent_radius=0.240 bar=1.195x0.141 aspect=8.475 slot=0.199x0.848 yaw=0.786 room=4.028
# feasible by reference: reference: a way with grasp end-, 54 yaw step(s) of 2.5 deg (grid 0.020 m, 18595782 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.100 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 45.034 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 54 yaw step(s) of 2.5 deg (grid 0.020 m, 18595782 nodes expanded)
name: turned-slot_test2_012
bounds: [-2.164, -2.164, 2.164, 3.012]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.908, 0.275]
object: {name: bar, shape: {box: [1.195, 0.141, 0.100]}, start: [1.365, -1.297, -0.786], mass: 0.3}
goal: {center: [0.649, 2.164], size: [0.199, 0.100]}
obstacles:
  - {shape: {box: [4.228, 0.100, 0.300]}, pose: [-0.000, -2.064]}
  - {shape: {box: [0.100, 4.028, 0.300]}, pose: [2.064, 0.000]}
  - {shape: {box: [0.100, 4.028, 0.300]}, pose: [-2.064, 0.000]}
  - {shape: {box: [1.366, 0.948, 0.300]}, pose: [1.431, 2.488]}
  - {shape: {box: [2.664, 0.948, 0.300]}, pose: [-0.782, 2.488]}
  - {shape: {box: [0.199, 0.100, 0.300]}, pose: [0.649, 2.912]}
