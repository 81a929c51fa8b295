# turned-slot_test3_044: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000047: agent_radius=0.120 bar=1.006x0.145 aspect=6.938 slot=0.181x0.756 yaw=-0.927 room=3.156
# feasible by reference: reference: a way with grasp side+ +0.25L, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 3860572 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.103 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 53.113 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 3860572 nodes expanded)
name: turned-slot_test3_044
bounds: [-1.728, -1.728, 1.728, 2.484]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [0.748, -0.737]
object: {name: bar, shape: {box: [1.006, 0.145, 0.100]}, start: [-0.128, -0.299, 0.927], mass: 0.3}
goal: {center: [-0.750, 1.731], size: [0.181, 0.100]}
obstacles:
  - {shape: {box: [3.356, 0.100, 0.300]}, pose: [-0.000, -1.628]}
  - {shape: {box: [0.100, 3.156, 0.300]}, pose: [1.628, 0.000]}
  - {shape: {box: [0.100, 3.156, 0.300]}, pose: [-1.628, 0.000]}
  - {shape: {box: [2.338, 0.856, 0.300]}, pose: [0.509, 2.006]}
  - {shape: {box: [0.838, 0.856, 0.300]}, pose: [-1.259, 2.006]}
  - {shape: {box: [0.181, 0.100, 0.300]}, pose: [-0.750, 2.384]}
