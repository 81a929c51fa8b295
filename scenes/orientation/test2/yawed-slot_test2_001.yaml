# yawed-slot_test2_001: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 104 yaw step(s) of 2.5 deg (grid 0.020 m, 1079250 nodes expanded)
# needs a turn: the goal yaw 0.498 rad is 2.274 rad from the start yaw 2.772 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000001: agent_radius=0.150 shape=stick aspect=3 object=0.463x0.154 walls=1 clearance=0.046 gap=0.392 slot=0.214 wall_thickness=0.163 yaw=2.772 goal_yaw=0.498 yaw_tolerance=0.200
name: yawed-slot_test2_001
bounds: [-1.562, -1.205, 1.562, 1.205]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-0.667, -0.091]
object:
  shape: {box: [0.463, 0.154, 0.200]}
  start: [-0.890, -0.999, 2.772]
goal: {center: [0.379, -0.598], size: [0.300, 0.300], yaw: 0.498, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.163, 0.568, 0.4]}, pose: [-0.020, -0.921]}
  - {shape: {box: [0.163, 0.988, 0.4]}, pose: [-0.020, 0.071]}
  - {shape: {box: [0.495, 0.100, 0.4]}, pose: [-1.314, 0.515]}
  - {shape: {box: [0.573, 0.100, 0.4]}, pose: [-0.388, 0.515]}
  - {shape: {box: [0.795, 0.100, 0.4]}, pose: [0.459, 0.515]}
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [1.405, 0.515]}
