# yawed-slot_dev_016: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 96 yaw step(s) of 2.5 deg (grid 0.020 m, 3543498 nodes expanded)
# needs a turn: the goal yaw -2.558 rad is 0.313 rad from the start yaw -2.871 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 30: agent_radius=0.220 shape=stick aspect=3 object=0.542x0.181 walls=2 clearance=0.016 gap=0.472 slot=0.241 wall_thickness=0.242 yaw=-2.871 goal_yaw=-2.558 yaw_tolerance=0.200
name: yawed-slot_dev_016
bounds: [-3.277, -1.135, 3.277, 1.135]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-2.794, -0.128]
object:
  shape: {box: [0.542, 0.181, 0.200]}
  start: [-2.193, -0.307, -2.871]
goal: {center: [2.502, 0.081], size: [0.300, 0.300], yaw: -2.558, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.242, 0.542, 0.4]}, pose: [-1.106, -0.864]}
  - {shape: {box: [0.242, 0.778, 0.4]}, pose: [-1.106, 0.036]}
  - {shape: {box: [0.242, 0.863, 0.4]}, pose: [1.216, -0.704]}
  - {shape: {box: [0.242, 0.457, 0.4]}, pose: [1.216, 0.197]}
  - {shape: {box: [1.342, 0.100, 0.4]}, pose: [-2.606, 0.375]}
  - {shape: {box: [0.236, 0.100, 0.4]}, pose: [-1.345, 0.375]}
  - {shape: {box: [0.834, 0.100, 0.4]}, pose: [-0.568, 0.375]}
  - {shape: {box: [0.774, 0.100, 0.4]}, pose: [0.708, 0.375]}
  - {shape: {box: [1.357, 0.100, 0.4]}, pose: [2.016, 0.375]}
  - {shape: {box: [0.111, 0.100, 0.4]}, pose: [3.221, 0.375]}
