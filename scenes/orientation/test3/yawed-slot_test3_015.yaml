# yawed-slot_test3_015: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 78 yaw step(s) of 2.5 deg (grid 0.020 m, 1574901 nodes expanded)
# needs a turn: the goal yaw -2.691 rad is 2.946 rad from the start yaw 0.646 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000027: agent_radius=0.110 shape=stick aspect=5 object=0.503x0.101 walls=2 clearance=0.028 gap=0.276 slot=0.161 wall_thickness=0.203 yaw=0.646 goal_yaw=-2.691 yaw_tolerance=0.200
name: yawed-slot_test3_015
bounds: [-2.368, -1.075, 2.368, 1.075]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-1.155, -0.706]
object:
  shape: {box: [0.503, 0.101, 0.200]}
  start: [-1.788, -0.782, 0.646]
goal: {center: [1.446, -0.695], size: [0.300, 0.300], yaw: -2.691, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.203, 0.190, 0.4]}, pose: [-0.866, -0.980]}
  - {shape: {box: [0.203, 1.110, 0.4]}, pose: [-0.866, -0.170]}
  - {shape: {box: [0.203, 0.701, 0.4]}, pose: [0.977, -0.725]}
  - {shape: {box: [0.203, 0.599, 0.4]}, pose: [0.977, 0.086]}
  - {shape: {box: [0.099, 0.100, 0.4]}, pose: [-2.318, 0.335]}
  - {shape: {box: [1.025, 0.100, 0.4]}, pose: [-1.480, 0.335]}
  - {shape: {box: [0.072, 0.100, 0.4]}, pose: [-0.729, 0.335]}
  - {shape: {box: [1.292, 0.100, 0.4]}, pose: [0.229, 0.335]}
  - {shape: {box: [0.641, 0.100, 0.4]}, pose: [1.398, 0.335]}
  - {shape: {box: [0.373, 0.100, 0.4]}, pose: [2.182, 0.335]}
