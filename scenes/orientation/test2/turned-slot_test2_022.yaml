# turned-slot_test2_022: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000025: agent_radius=0.170 bar=1.083x0.249 aspect=4.349 slot=0.285x0.847 yaw=-0.913 room=3.410
# feasible by reference: reference: a way with grasp end+, 15 yaw step(s) of 2.5 deg (grid 0.020 m, 13940392 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.155 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 52.311 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 15 yaw step(s) of 2.5 deg (grid 0.020 m, 13940392 nodes expanded)
name: turned-slot_test2_022
bounds: [-1.855, -1.855, 1.855, 2.702]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.166, 1.292]
object: {name: bar, shape: {box: [1.083, 0.249, 0.100]}, start: [-0.397, 0.496, -0.913], mass: 0.3}
goal: {center: [-0.321, 1.910], size: [0.285, 0.100]}
obstacles:
  - {shape: {box: [3.610, 0.100, 0.300]}, pose: [0.000, -1.755]}
  - {shape: {box: [0.100, 3.410, 0.300]}, pose: [-1.755, 0.000]}
  - {shape: {box: [0.100, 3.410, 0.300]}, pose: [1.755, 0.000]}
  - {shape: {box: [1.342, 0.947, 0.300]}, pose: [-1.134, 2.179]}
  - {shape: {box: [1.984, 0.947, 0.300]}, pose: [0.813, 2.179]}
  - {shape: {box: [0.285, 0.100, 0.300]}, pose: [-0.321, 2.602]}
