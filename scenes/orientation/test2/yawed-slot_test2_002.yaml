# yawed-slot_test2_002: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x -0.25, 155 yaw step(s) of 2.5 deg (grid 0.020 m, 4826037 nodes expanded)
# needs a turn: the goal yaw 0.128 rad is 1.790 rad from the start yaw -1.662 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000003: agent_radius=0.180 shape=stick aspect=5 object=0.693x0.139 walls=2 clearance=0.032 gap=0.424 slot=0.199 wall_thickness=0.393 yaw=-1.662 goal_yaw=0.128 yaw_tolerance=0.200
name: yawed-slot_test2_002
bounds: [-3.348, -1.220, 3.348, 1.220]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-3.018, -0.914]
object:
  shape: {box: [0.693, 0.139, 0.200]}
  start: [-2.025, -0.710, -1.662]
goal: {center: [1.923, -0.365], size: [0.300, 0.300], yaw: 0.128, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.393, 0.463, 0.4]}, pose: [-1.122, -0.989]}
  - {shape: {box: [0.393, 1.168, 0.4]}, pose: [-1.122, 0.026]}
  - {shape: {box: [0.393, 1.086, 0.4]}, pose: [1.042, -0.677]}
  - {shape: {box: [0.393, 0.546, 0.4]}, pose: [1.042, 0.337]}
  - {shape: {box: [0.084, 0.100, 0.4]}, pose: [-3.306, 0.560]}
  - {shape: {box: [1.522, 0.100, 0.4]}, pose: [-2.079, 0.560]}
  - {shape: {box: [0.527, 0.100, 0.4]}, pose: [-0.662, 0.560]}
  - {shape: {box: [0.819, 0.100, 0.4]}, pose: [0.436, 0.560]}
  - {shape: {box: [0.286, 0.100, 0.4]}, pose: [1.381, 0.560]}
  - {shape: {box: [1.400, 0.100, 0.4]}, pose: [2.648, 0.560]}
