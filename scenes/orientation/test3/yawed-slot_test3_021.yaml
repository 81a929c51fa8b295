# yawed-slot_test3_021: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 120 yaw step(s) of 2.5 deg (grid 0.020 m, 1465030 nodes expanded)
# needs a turn: the goal yaw -0.790 rad is 1.389 rad from the start yaw -2.179 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000034: agent_radius=0.150 shape=stick aspect=5 object=0.559x0.112 walls=2 clearance=0.031 gap=0.362 slot=0.172 wall_thickness=0.259 yaw=-2.179 goal_yaw=-0.790 yaw_tolerance=0.200
name: yawed-slot_test3_021
bounds: [-2.679, -1.085, 2.679, 1.085]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-2.235, -0.856]
object:
  shape: {box: [0.559, 0.112, 0.200]}
  start: [-1.559, -0.428, -2.179]
goal: {center: [1.982, -0.312], size: [0.300, 0.300], yaw: -0.790, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.259, 0.190, 0.4]}, pose: [-0.970, -0.990]}
  - {shape: {box: [0.259, 1.278, 0.4]}, pose: [-0.970, -0.084]}
  - {shape: {box: [0.259, 0.734, 0.4]}, pose: [0.760, -0.718]}
  - {shape: {box: [0.259, 0.734, 0.4]}, pose: [0.760, 0.188]}
  - {shape: {box: [0.277, 0.100, 0.4]}, pose: [-2.541, 0.505]}
  - {shape: {box: [0.941, 0.100, 0.4]}, pose: [-1.570, 0.505]}
  - {shape: {box: [0.200, 0.100, 0.4]}, pose: [-0.740, 0.505]}
  - {shape: {box: [0.908, 0.100, 0.4]}, pose: [0.176, 0.505]}
  - {shape: {box: [0.574, 0.100, 0.4]}, pose: [1.176, 0.505]}
  - {shape: {box: [0.854, 0.100, 0.4]}, pose: [2.252, 0.505]}
