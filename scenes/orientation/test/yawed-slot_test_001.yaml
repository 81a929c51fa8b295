# yawed-slot_test_001: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 113 yaw step(s) of 2.5 deg (grid 0.020 m, 1924234 nodes expanded)
# needs a turn: the goal yaw -2.614 rad is 0.645 rad from the start yaw 3.024 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000004: agent_radius=0.210 shape=stick aspect=2 object=0.563x0.282 walls=2 clearance=0.038 gap=0.496 slot=0.342 wall_thickness=0.263 yaw=3.024 goal_yaw=-2.614 yaw_tolerance=0.200
name: yawed-slot_test_001
bounds: [-3.328, -1.365, 3.328, 1.365]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.642, -0.492]
object:
  shape: {box: [0.563, 0.282, 0.200]}
  start: [-1.841, 0.182, 3.024]
goal: {center: [2.967, -0.243], size: [0.300, 0.300], yaw: -2.614, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.263, 0.637, 0.4]}, pose: [-1.067, -1.046]}
  - {shape: {box: [0.263, 1.071, 0.4]}, pose: [-1.067, 0.149]}
  - {shape: {box: [0.263, 0.713, 0.4]}, pose: [1.397, -1.008]}
  - {shape: {box: [0.263, 0.995, 0.4]}, pose: [1.397, 0.187]}
  - {shape: {box: [0.906, 0.100, 0.4]}, pose: [-2.875, 0.635]}
  - {shape: {box: [0.728, 0.100, 0.4]}, pose: [-1.562, 0.635]}
  - {shape: {box: [1.504, 0.100, 0.4]}, pose: [-0.183, 0.635]}
  - {shape: {box: [0.200, 0.100, 0.4]}, pose: [1.165, 0.635]}
  - {shape: {box: [1.247, 0.100, 0.4]}, pose: [2.151, 0.635]}
  - {shape: {box: [0.057, 0.100, 0.4]}, pose: [3.299, 0.635]}
