# yawed-slot_dev_013: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 1236657 nodes expanded)
# needs a turn: the goal yaw 0.448 rad is 2.653 rad from the start yaw 3.101 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 25: agent_radius=0.130 shape=stick aspect=3 object=0.409x0.136 walls=3 clearance=0.038 gap=0.336 slot=0.196 wall_thickness=0.109 yaw=3.101 goal_yaw=0.448 yaw_tolerance=0.200
name: yawed-slot_dev_013
bounds: [-3.074, -0.950, 3.074, 0.950]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-2.905, -0.661]
object:
  shape: {box: [0.409, 0.136, 0.200]}
  start: [-2.353, -0.134, 3.101]
goal: {center: [2.224, -0.113], size: [0.300, 0.300], yaw: 0.448, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.109, 0.676, 0.4]}, pose: [-1.499, -0.612]}
  - {shape: {box: [0.109, 0.328, 0.4]}, pose: [-1.499, 0.086]}
  - {shape: {box: [0.109, 0.298, 0.4]}, pose: [-0.050, -0.801]}
  - {shape: {box: [0.109, 0.706, 0.4]}, pose: [-0.050, -0.103]}
  - {shape: {box: [0.109, 0.385, 0.4]}, pose: [1.649, -0.758]}
  - {shape: {box: [0.109, 0.619, 0.4]}, pose: [1.649, -0.059]}
  - {shape: {box: [0.201, 0.100, 0.4]}, pose: [-2.973, 0.200]}
  - {shape: {box: [0.983, 0.100, 0.4]}, pose: [-2.045, 0.200]}
  - {shape: {box: [0.617, 0.100, 0.4]}, pose: [-1.136, 0.200]}
  - {shape: {box: [0.387, 0.100, 0.4]}, pose: [-0.298, 0.200]}
  - {shape: {box: [0.787, 0.100, 0.4]}, pose: [0.398, 0.200]}
  - {shape: {box: [0.467, 0.100, 0.4]}, pose: [1.361, 0.200]}
  - {shape: {box: [0.326, 0.100, 0.4]}, pose: [1.866, 0.200]}
  - {shape: {box: [0.708, 0.100, 0.4]}, pose: [2.720, 0.200]}
