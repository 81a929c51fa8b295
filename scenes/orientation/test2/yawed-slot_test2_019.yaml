# yawed-slot_test2_019: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 110 yaw step(s) of 2.5 deg (grid 0.020 m, 8470128 nodes expanded)
# needs a turn: the goal yaw -3.018 rad is 2.533 rad from the start yaw -0.485 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000034: agent_radius=0.250 shape=stick aspect=3 object=0.761x0.254 walls=4 clearance=0.025 gap=0.550 slot=0.314 wall_thickness=0.461 yaw=-0.485 goal_yaw=-3.018 yaw_tolerance=0.200
name: yawed-slot_test2_019
bounds: [-7.102, -1.575, 7.102, 1.575]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-5.069, 0.118]
object:
  shape: {box: [0.761, 0.254, 0.200]}
  start: [-5.335, -0.318, -0.485]
goal: {center: [5.393, -0.461], size: [0.300, 0.300], yaw: -3.018, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.461, 1.430, 0.4]}, pose: [-4.391, -0.860]}
  - {shape: {box: [0.461, 0.586, 0.4]}, pose: [-4.391, 0.462]}
  - {shape: {box: [0.461, 0.891, 0.4]}, pose: [-1.440, -1.129]}
  - {shape: {box: [0.461, 1.125, 0.4]}, pose: [-1.440, 0.193]}
  - {shape: {box: [0.461, 1.441, 0.4]}, pose: [1.520, -0.854]}
  - {shape: {box: [0.461, 0.575, 0.4]}, pose: [1.520, 0.468]}
  - {shape: {box: [0.461, 0.309, 0.4]}, pose: [4.511, -1.420]}
  - {shape: {box: [0.461, 1.707, 0.4]}, pose: [4.511, -0.098]}
  - {shape: {box: [1.173, 0.100, 0.4]}, pose: [-6.515, 0.705]}
  - {shape: {box: [0.757, 0.100, 0.4]}, pose: [-5.000, 0.705]}
  - {shape: {box: [1.671, 0.100, 0.4]}, pose: [-3.325, 0.705]}
  - {shape: {box: [0.269, 0.100, 0.4]}, pose: [-1.805, 0.705]}
  - {shape: {box: [1.521, 0.100, 0.4]}, pose: [-0.449, 0.705]}
  - {shape: {box: [0.429, 0.100, 0.4]}, pose: [1.076, 0.705]}
  - {shape: {box: [0.169, 0.100, 0.4]}, pose: [1.836, 0.705]}
  - {shape: {box: [1.811, 0.100, 0.4]}, pose: [3.375, 0.705]}
  - {shape: {box: [0.780, 0.100, 0.4]}, pose: [5.132, 0.705]}
  - {shape: {box: [1.030, 0.100, 0.4]}, pose: [6.587, 0.705]}
