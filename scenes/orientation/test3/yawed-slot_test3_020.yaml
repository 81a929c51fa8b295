# yawed-slot_test3_020: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 1298905 nodes expanded)
# needs a turn: no
# yawed-slot seed 3000033: agent_radius=0.140 shape=stick aspect=4 object=0.417x0.104 walls=2 clearance=0.014 gap=0.308 slot=0.164 wall_thickness=0.117 yaw=2.946 goal_yaw=2.846 yaw_tolerance=0.200
name: yawed-slot_test3_020
bounds: [-2.217, -1.055, 2.217, 1.055]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.244, -0.887]
object:
  shape: {box: [0.417, 0.104, 0.200]}
  start: [-1.464, 0.145, 2.946]
goal: {center: [1.681, -0.763], size: [0.300, 0.300], yaw: 2.846, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.117, 0.585, 0.4]}, pose: [-0.808, -0.763]}
  - {shape: {box: [0.117, 0.661, 0.4]}, pose: [-0.808, 0.024]}
  - {shape: {box: [0.117, 0.454, 0.4]}, pose: [0.688, -0.828]}
  - {shape: {box: [0.117, 0.792, 0.4]}, pose: [0.688, -0.041]}
  - {shape: {box: [0.254, 0.100, 0.4]}, pose: [-2.090, 0.305]}
  - {shape: {box: [0.788, 0.100, 0.4]}, pose: [-1.261, 0.305]}
  - {shape: {box: [0.693, 0.100, 0.4]}, pose: [-0.403, 0.305]}
  - {shape: {box: [0.379, 0.100, 0.4]}, pose: [0.440, 0.305]}
  - {shape: {box: [0.728, 0.100, 0.4]}, pose: [1.111, 0.305]}
  - {shape: {box: [0.434, 0.100, 0.4]}, pose: [2.000, 0.305]}
