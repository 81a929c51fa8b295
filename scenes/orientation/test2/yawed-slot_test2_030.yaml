# yawed-slot_test2_030: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 79 yaw step(s) of 2.5 deg (grid 0.020 m, 2143282 nodes expanded)
# needs a turn: the goal yaw 3.001 rad is 0.749 rad from the start yaw -2.533 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000049: agent_radius=0.160 shape=stick aspect=4 object=0.645x0.161 walls=3 clearance=0.018 gap=0.356 slot=0.221 wall_thickness=0.345 yaw=-2.533 goal_yaw=3.001 yaw_tolerance=0.200
name: yawed-slot_test2_030
bounds: [-3.997, -1.040, 3.997, 1.040]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-3.238, -0.837]
object:
  shape: {box: [0.645, 0.161, 0.200]}
  start: [-3.037, -0.382, -2.533]
goal: {center: [3.221, -0.220], size: [0.300, 0.300], yaw: 3.001, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.345, 0.274, 0.4]}, pose: [-2.035, -0.903]}
  - {shape: {box: [0.345, 0.936, 0.4]}, pose: [-2.035, -0.078]}
  - {shape: {box: [0.345, 0.807, 0.4]}, pose: [0.050, -0.636]}
  - {shape: {box: [0.345, 0.402, 0.4]}, pose: [0.050, 0.189]}
  - {shape: {box: [0.345, 0.831, 0.4]}, pose: [2.115, -0.624]}
  - {shape: {box: [0.345, 0.378, 0.4]}, pose: [2.115, 0.201]}
  - {shape: {box: [0.980, 0.100, 0.4]}, pose: [-3.507, 0.340]}
  - {shape: {box: [0.454, 0.100, 0.4]}, pose: [-2.434, 0.340]}
  - {shape: {box: [0.457, 0.100, 0.4]}, pose: [-1.634, 0.340]}
  - {shape: {box: [0.927, 0.100, 0.4]}, pose: [-0.586, 0.340]}
  - {shape: {box: [0.912, 0.100, 0.4]}, pose: [0.679, 0.340]}
  - {shape: {box: [0.452, 0.100, 0.4]}, pose: [1.716, 0.340]}
  - {shape: {box: [0.576, 0.100, 0.4]}, pose: [2.575, 0.340]}
  - {shape: {box: [0.778, 0.100, 0.4]}, pose: [3.609, 0.340]}
