# turned-slot_test2_059: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000067: agent_radius=0.130 bar=1.058x0.157 aspect=6.739 slot=0.191x0.788 yaw=-0.055 room=3.324
# feasible by reference: reference: a way with grasp side- +0.25L, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 10686880 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.109 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 3.151 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side- +0.25L, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 10686880 nodes expanded)
name: turned-slot_test2_059
bounds: [-1.812, -1.812, 1.812, 2.600]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-0.199, -1.167]
object: {name: bar, shape: {box: [1.058, 0.157, 0.100]}, start: [0.154, -0.256, 0.055], mass: 0.3}
goal: {center: [0.275, 1.821], size: [0.191, 0.100]}
obstacles:
  - {shape: {box: [3.524, 0.100, 0.300]}, pose: [-0.000, -1.712]}
  - {shape: {box: [0.100, 3.324, 0.300]}, pose: [1.712, 0.000]}
  - {shape: {box: [0.100, 3.324, 0.300]}, pose: [-1.712, 0.000]}
  - {shape: {box: [1.392, 0.888, 0.300]}, pose: [1.066, 2.106]}
  - {shape: {box: [1.942, 0.888, 0.300]}, pose: [-0.791, 2.106]}
  - {shape: {box: [0.191, 0.100, 0.300]}, pose: [0.275, 2.500]}
