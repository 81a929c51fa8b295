# yawed-slot_test3_023: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 98 yaw step(s) of 2.5 deg (grid 0.020 m, 1908924 nodes expanded)
# needs a turn: the goal yaw 2.027 rad is 2.578 rad from the start yaw -0.551 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000036: agent_radius=0.210 shape=stick aspect=3 object=0.691x0.230 walls=2 clearance=0.043 gap=0.506 slot=0.290 wall_thickness=0.391 yaw=-0.551 goal_yaw=2.027 yaw_tolerance=0.200
name: yawed-slot_test3_023
bounds: [-3.396, -1.275, 3.396, 1.275]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-2.720, 0.122]
object:
  shape: {box: [0.691, 0.230, 0.200]}
  start: [-2.109, -0.114, -0.551]
goal: {center: [2.389, -0.508], size: [0.300, 0.300], yaw: 2.027, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.391, 0.447, 0.4]}, pose: [-1.330, -1.052]}
  - {shape: {box: [0.391, 1.143, 0.4]}, pose: [-1.330, 0.033]}
  - {shape: {box: [0.391, 0.229, 0.4]}, pose: [0.941, -1.161]}
  - {shape: {box: [0.391, 1.361, 0.4]}, pose: [0.941, -0.076]}
  - {shape: {box: [0.287, 0.100, 0.4]}, pose: [-3.252, 0.555]}
  - {shape: {box: [1.077, 0.100, 0.4]}, pose: [-2.064, 0.555]}
  - {shape: {box: [1.259, 0.100, 0.4]}, pose: [-0.505, 0.555]}
  - {shape: {box: [0.115, 0.100, 0.4]}, pose: [0.688, 0.555]}
  - {shape: {box: [1.429, 0.100, 0.4]}, pose: [1.851, 0.555]}
  - {shape: {box: [0.325, 0.100, 0.4]}, pose: [3.234, 0.555]}
