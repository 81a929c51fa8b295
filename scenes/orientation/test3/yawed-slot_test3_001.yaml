# yawed-slot_test3_001: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x -0.25, 93 yaw step(s) of 2.5 deg (grid 0.020 m, 2416481 nodes expanded)
# needs a turn: the goal yaw 0.676 rad is 2.060 rad from the start yaw -1.384 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000002: agent_radius=0.110 shape=stick aspect=4 object=0.413x0.103 walls=1 clearance=0.019 gap=0.258 slot=0.163 wall_thickness=0.113 yaw=-1.384 goal_yaw=0.676 yaw_tolerance=0.200
name: yawed-slot_test3_001
bounds: [-1.582, -0.835, 1.582, 0.835]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.855, -0.700]
object:
  shape: {box: [0.413, 0.103, 0.200]}
  start: [-0.493, -0.391, -1.384]
goal: {center: [0.716, -0.345], size: [0.300, 0.300], yaw: 0.676, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.113, 0.223, 0.4]}, pose: [0.085, -0.724]}
  - {shape: {box: [0.113, 0.715, 0.4]}, pose: [0.085, -0.092]}
  - {shape: {box: [0.212, 0.100, 0.4]}, pose: [-1.476, 0.215]}
  - {shape: {box: [1.140, 0.100, 0.4]}, pose: [-0.542, 0.215]}
  - {shape: {box: [0.593, 0.100, 0.4]}, pose: [0.438, 0.215]}
  - {shape: {box: [0.589, 0.100, 0.4]}, pose: [1.287, 0.215]}
