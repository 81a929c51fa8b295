# yawed-slot_test_014: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 974691 nodes expanded)
# needs a turn: the goal yaw 1.711 rad is 2.383 rad from the start yaw -2.189 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000030: agent_radius=0.120 shape=stick aspect=4 object=0.399x0.100 walls=2 clearance=0.030 gap=0.300 slot=0.160 wall_thickness=0.099 yaw=-2.189 goal_yaw=1.711 yaw_tolerance=0.200
name: yawed-slot_test_014
bounds: [-2.114, -0.875, 2.114, 0.875]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.867, -0.525]
object:
  shape: {box: [0.399, 0.100, 0.200]}
  start: [-1.290, -0.074, -2.189]
goal: {center: [1.616, -0.371], size: [0.300, 0.300], yaw: 1.711, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.099, 0.804, 0.4]}, pose: [-0.774, -0.473]}
  - {shape: {box: [0.099, 0.256, 0.4]}, pose: [-0.774, 0.217]}
  - {shape: {box: [0.099, 0.752, 0.4]}, pose: [0.804, -0.499]}
  - {shape: {box: [0.099, 0.308, 0.4]}, pose: [0.804, 0.191]}
  - {shape: {box: [0.347, 0.100, 0.4]}, pose: [-1.940, 0.295]}
  - {shape: {box: [0.643, 0.100, 0.4]}, pose: [-1.145, 0.295]}
  - {shape: {box: [0.099, 0.100, 0.4]}, pose: [-0.675, 0.295]}
  - {shape: {box: [1.081, 0.100, 0.4]}, pose: [0.215, 0.295]}
  - {shape: {box: [0.441, 0.100, 0.4]}, pose: [1.075, 0.295]}
  - {shape: {box: [0.519, 0.100, 0.4]}, pose: [1.854, 0.295]}
