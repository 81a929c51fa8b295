# turned-slot_test_014: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000015: agent_radius=0.140 bar=1.062x0.139 aspect=7.640 slot=0.173x0.781 yaw=-1.108 room=3.698
# feasible by reference: reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 18692550 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.100 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.034 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.484 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 18692550 nodes expanded)
name: turned-slot_test_014
bounds: [-1.999, -2.780, 1.999, 1.999]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.024, -0.915]
object: {name: bar, shape: {box: [1.062, 0.139, 0.100]}, start: [1.171, 0.078, 1.108], mass: 0.3}
goal: {center: [0.845, -1.999], size: [0.173, 0.100]}
obstacles:
  - {shape: {box: [3.898, 0.100, 0.300]}, pose: [0.000, 1.899]}
  - {shape: {box: [0.100, 3.698, 0.300]}, pose: [-1.899, -0.000]}
  - {shape: {box: [0.100, 3.698, 0.300]}, pose: [1.899, -0.000]}
  - {shape: {box: [2.708, 0.881, 0.300]}, pose: [-0.595, -2.290]}
  - {shape: {box: [1.018, 0.881, 0.300]}, pose: [1.440, -2.290]}
  - {shape: {box: [0.173, 0.100, 0.300]}, pose: [0.845, -2.680]}
