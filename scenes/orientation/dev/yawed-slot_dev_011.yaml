# yawed-slot_dev_011: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 80 yaw step(s) of 2.5 deg (grid 0.020 m, 763682 nodes expanded)
# needs a turn: the goal yaw 0.121 rad is 0.335 rad from the start yaw -0.214 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 21: agent_radius=0.100 shape=stick aspect=4 object=0.369x0.092 walls=1 clearance=0.015 gap=0.230 slot=0.152 wall_thickness=0.069 yaw=-0.214 goal_yaw=0.121 yaw_tolerance=0.200
name: yawed-slot_dev_011
bounds: [-1.339, -0.815, 1.339, 0.815]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.658, -0.686]
object:
  shape: {box: [0.369, 0.092, 0.200]}
  start: [-0.246, -0.092, -0.214]
goal: {center: [1.059, -0.080], size: [0.300, 0.300], yaw: 0.121, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.069, 0.763, 0.4]}, pose: [0.075, -0.434]}
  - {shape: {box: [0.069, 0.225, 0.4]}, pose: [0.075, 0.213]}
  - {shape: {box: [0.880, 0.100, 0.4]}, pose: [-0.899, 0.275]}
  - {shape: {box: [0.270, 0.100, 0.4]}, pose: [-0.094, 0.275]}
  - {shape: {box: [0.653, 0.100, 0.4]}, pose: [0.436, 0.275]}
  - {shape: {box: [0.347, 0.100, 0.4]}, pose: [1.166, 0.275]}
