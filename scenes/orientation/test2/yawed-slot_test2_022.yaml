# yawed-slot_test2_022: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 1653803 nodes expanded)
# needs a turn: the goal yaw 1.030 rad is 1.833 rad from the start yaw 2.863 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000039: agent_radius=0.120 shape=stick aspect=5 object=0.425x0.085 walls=1 clearance=0.042 gap=0.324 slot=0.145 wall_thickness=0.125 yaw=2.863 goal_yaw=1.030 yaw_tolerance=0.200
name: yawed-slot_test2_022
bounds: [-1.558, -1.130, 1.558, 1.130]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-0.617, -0.387]
object:
  shape: {box: [0.425, 0.085, 0.200]}
  start: [-0.665, -0.073, 2.863]
goal: {center: [1.284, -0.552], size: [0.300, 0.300], yaw: 1.030, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.125, 0.748, 0.4]}, pose: [0.005, -0.756]}
  - {shape: {box: [0.125, 0.747, 0.4]}, pose: [0.005, 0.137]}
  - {shape: {box: [0.603, 0.100, 0.4]}, pose: [-1.256, 0.460]}
  - {shape: {box: [0.573, 0.100, 0.4]}, pose: [-0.344, 0.460]}
  - {shape: {box: [0.532, 0.100, 0.4]}, pose: [0.333, 0.460]}
  - {shape: {box: [0.634, 0.100, 0.4]}, pose: [1.240, 0.460]}
