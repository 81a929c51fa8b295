# yawed-slot_test3_010: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 871271 nodes expanded)
# needs a turn: the goal yaw 0.463 rad is 1.153 rad from the start yaw -0.690 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000019: agent_radius=0.110 shape=stick aspect=5 object=0.414x0.083 walls=3 clearance=0.041 gap=0.302 slot=0.143 wall_thickness=0.114 yaw=-0.690 goal_yaw=0.463 yaw_tolerance=0.200
name: yawed-slot_test3_010
bounds: [-2.761, -0.830, 2.761, 0.830]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.388, -0.356]
object:
  shape: {box: [0.414, 0.083, 0.200]}
  start: [-1.865, -0.236, -0.690]
goal: {center: [2.215, -0.395], size: [0.300, 0.300], yaw: 0.463, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.114, 0.645, 0.4]}, pose: [-1.534, -0.507]}
  - {shape: {box: [0.114, 0.302, 0.4]}, pose: [-1.534, 0.109]}
  - {shape: {box: [0.114, 0.558, 0.4]}, pose: [-0.220, -0.551]}
  - {shape: {box: [0.114, 0.389, 0.4]}, pose: [-0.220, 0.066]}
  - {shape: {box: [0.114, 0.593, 0.4]}, pose: [1.204, -0.534]}
  - {shape: {box: [0.114, 0.355, 0.4]}, pose: [1.204, 0.083]}
  - {shape: {box: [0.466, 0.100, 0.4]}, pose: [-2.528, 0.210]}
  - {shape: {box: [0.402, 0.100, 0.4]}, pose: [-1.792, 0.210]}
  - {shape: {box: [0.838, 0.100, 0.4]}, pose: [-1.058, 0.210]}
  - {shape: {box: [0.060, 0.100, 0.4]}, pose: [-0.307, 0.210]}
  - {shape: {box: [0.155, 0.100, 0.4]}, pose: [-0.086, 0.210]}
  - {shape: {box: [0.853, 0.100, 0.4]}, pose: [0.720, 0.210]}
  - {shape: {box: [1.095, 0.100, 0.4]}, pose: [1.808, 0.210]}
  - {shape: {box: [0.103, 0.100, 0.4]}, pose: [2.709, 0.210]}
