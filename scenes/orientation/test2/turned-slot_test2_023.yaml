# turned-slot_test2_023: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000026: agent_radius=0.220 bar=1.015x0.111 aspect=9.144 slot=0.151x0.742 yaw=-0.167 room=3.472
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 16361131 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.085 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 9.568 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 16361131 nodes expanded)
name: turned-slot_test2_023
bounds: [-1.886, -1.886, 1.886, 2.628]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-0.943, -1.037]
object: {name: bar, shape: {box: [1.015, 0.111, 0.100]}, start: [-0.421, -0.371, 0.167], mass: 0.3}
goal: {center: [-0.559, 1.871], size: [0.151, 0.100]}
obstacles:
  - {shape: {box: [3.672, 0.100, 0.300]}, pose: [-0.000, -1.786]}
  - {shape: {box: [0.100, 3.472, 0.300]}, pose: [1.786, 0.000]}
  - {shape: {box: [0.100, 3.472, 0.300]}, pose: [-1.786, 0.000]}
  - {shape: {box: [2.320, 0.842, 0.300]}, pose: [0.676, 2.157]}
  - {shape: {box: [1.202, 0.842, 0.300]}, pose: [-1.235, 2.157]}
  - {shape: {box: [0.151, 0.100, 0.300]}, pose: [-0.559, 2.528]}
