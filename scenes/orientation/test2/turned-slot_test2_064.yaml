# turned-slot_test2_064: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000073: agent_radius=0.160 bar=0.717x0.121 aspect=5.926 slot=0.163x0.600 yaw=0.434 room=2.610
# feasible by reference: reference: a way with grasp end+, 46 yaw step(s) of 2.5 deg (grid 0.020 m, 9154272 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 24.866 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 46 yaw step(s) of 2.5 deg (grid 0.020 m, 9154272 nodes expanded)
name: turned-slot_test2_064
bounds: [-1.455, -1.455, 1.455, 2.055]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-0.636, -1.065]
object: {name: bar, shape: {box: [0.717, 0.121, 0.100]}, start: [0.468, -0.014, 0.434], mass: 0.3}
goal: {center: [-0.324, 1.446], size: [0.163, 0.100]}
obstacles:
  - {shape: {box: [2.810, 0.100, 0.300]}, pose: [0.000, -1.355]}
  - {shape: {box: [0.100, 2.610, 0.300]}, pose: [-1.355, 0.000]}
  - {shape: {box: [0.100, 2.610, 0.300]}, pose: [1.355, 0.000]}
  - {shape: {box: [1.000, 0.700, 0.300]}, pose: [-0.905, 1.655]}
  - {shape: {box: [1.648, 0.700, 0.300]}, pose: [0.581, 1.655]}
  - {shape: {box: [0.163, 0.100, 0.300]}, pose: [-0.324, 1.955]}
