# yawed-slot_test3_006: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 1843043 nodes expanded)
# needs a turn: the goal yaw -0.893 rad is 1.391 rad from the start yaw -2.284 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000009: agent_radius=0.160 shape=stick aspect=5 object=0.418x0.084 walls=3 clearance=0.015 gap=0.350 slot=0.144 wall_thickness=0.118 yaw=-2.284 goal_yaw=-0.893 yaw_tolerance=0.200
name: yawed-slot_test3_006
bounds: [-3.552, -1.040, 3.552, 1.040]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.087, 0.064]
object:
  shape: {box: [0.418, 0.084, 0.200]}
  start: [-2.808, -0.383, -2.284]
goal: {center: [3.216, -0.199], size: [0.300, 0.300], yaw: -0.893, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.118, 0.674, 0.4]}, pose: [-1.723, -0.703]}
  - {shape: {box: [0.118, 0.712, 0.4]}, pose: [-1.723, 0.134]}
  - {shape: {box: [0.118, 0.795, 0.4]}, pose: [-0.065, -0.643]}
  - {shape: {box: [0.118, 0.591, 0.4]}, pose: [-0.065, 0.195]}
  - {shape: {box: [0.118, 0.206, 0.4]}, pose: [1.783, -0.937]}
  - {shape: {box: [0.118, 1.180, 0.4]}, pose: [1.783, -0.100]}
  - {shape: {box: [1.014, 0.100, 0.4]}, pose: [-3.045, 0.440]}
  - {shape: {box: [0.406, 0.100, 0.4]}, pose: [-1.985, 0.440]}
  - {shape: {box: [0.613, 0.100, 0.4]}, pose: [-1.358, 0.440]}
  - {shape: {box: [0.577, 0.100, 0.4]}, pose: [-0.413, 0.440]}
  - {shape: {box: [0.314, 0.100, 0.4]}, pose: [0.151, 0.440]}
  - {shape: {box: [1.066, 0.100, 0.4]}, pose: [1.191, 0.440]}
  - {shape: {box: [0.654, 0.100, 0.4]}, pose: [2.169, 0.440]}
  - {shape: {box: [0.706, 0.100, 0.4]}, pose: [3.199, 0.440]}
