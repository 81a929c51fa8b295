# yawed-slot_test3_018: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 83 yaw step(s) of 2.5 deg (grid 0.020 m, 1161590 nodes expanded)
# needs a turn: the goal yaw 3.129 rad is 2.939 rad from the start yaw -0.215 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000030: agent_radius=0.180 shape=stick aspect=3 object=0.557x0.186 walls=1 clearance=0.044 gap=0.448 slot=0.246 wall_thickness=0.257 yaw=-0.215 goal_yaw=3.129 yaw_tolerance=0.200
name: yawed-slot_test3_018
bounds: [-1.808, -1.370, 1.808, 1.370]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-0.284, -0.705]
object:
  shape: {box: [0.557, 0.186, 0.200]}
  start: [-0.617, -1.109, -0.215]
goal: {center: [0.731, 0.172], size: [0.300, 0.300], yaw: 3.129, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.257, 1.181, 0.4]}, pose: [0.090, -0.780]}
  - {shape: {box: [0.257, 0.513, 0.4]}, pose: [0.090, 0.313]}
  - {shape: {box: [0.785, 0.100, 0.4]}, pose: [-1.416, 0.520]}
  - {shape: {box: [0.537, 0.100, 0.4]}, pose: [-0.307, 0.520]}
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [0.375, 0.520]}
  - {shape: {box: [0.829, 0.100, 0.4]}, pose: [1.394, 0.520]}
