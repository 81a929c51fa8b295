# yawed-slot_test2_021: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 119 yaw step(s) of 2.5 deg (grid 0.020 m, 1505433 nodes expanded)
# needs a turn: the goal yaw 0.652 rad is 0.790 rad from the start yaw -0.138 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000036: agent_radius=0.230 shape=stick aspect=3 object=0.746x0.249 walls=2 clearance=0.039 gap=0.538 slot=0.309 wall_thickness=0.446 yaw=-0.138 goal_yaw=0.652 yaw_tolerance=0.200
name: yawed-slot_test2_021
bounds: [-3.676, -1.280, 3.676, 1.280]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-3.381, 0.092]
object:
  shape: {box: [0.746, 0.249, 0.200]}
  start: [-2.441, -0.802, -0.138]
goal: {center: [1.937, -0.540], size: [0.300, 0.300], yaw: 0.652, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.446, 0.353, 0.4]}, pose: [-1.403, -1.104]}
  - {shape: {box: [0.446, 1.119, 0.4]}, pose: [-1.403, -0.059]}
  - {shape: {box: [0.446, 0.257, 0.4]}, pose: [1.123, -1.151]}
  - {shape: {box: [0.446, 1.214, 0.4]}, pose: [1.123, -0.107]}
  - {shape: {box: [0.617, 0.100, 0.4]}, pose: [-3.368, 0.450]}
  - {shape: {box: [0.895, 0.100, 0.4]}, pose: [-2.074, 0.450]}
  - {shape: {box: [0.730, 0.100, 0.4]}, pose: [-0.815, 0.450]}
  - {shape: {box: [0.812, 0.100, 0.4]}, pose: [0.494, 0.450]}
  - {shape: {box: [1.082, 0.100, 0.4]}, pose: [1.887, 0.450]}
  - {shape: {box: [0.710, 0.100, 0.4]}, pose: [3.321, 0.450]}
