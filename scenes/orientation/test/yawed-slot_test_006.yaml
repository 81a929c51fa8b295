# yawed-slot_test_006: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 1789073 nodes expanded)
# needs a turn: the goal yaw 1.706 rad is 1.972 rad from the start yaw -0.266 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000021: agent_radius=0.100 shape=stick aspect=5 object=0.377x0.075 walls=4 clearance=0.028 gap=0.256 slot=0.135 wall_thickness=0.077 yaw=-0.266 goal_yaw=1.706 yaw_tolerance=0.200
name: yawed-slot_test_006
bounds: [-3.454, -0.910, 3.454, 0.910]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-3.275, -0.449]
object:
  shape: {box: [0.377, 0.075, 0.200]}
  start: [-2.860, -0.361, -0.266]
goal: {center: [2.801, -0.083], size: [0.300, 0.300], yaw: 1.706, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.077, 0.641, 0.4]}, pose: [-2.035, -0.589]}
  - {shape: {box: [0.077, 0.364, 0.4]}, pose: [-2.035, 0.048]}
  - {shape: {box: [0.077, 0.274, 0.4]}, pose: [-0.409, -0.773]}
  - {shape: {box: [0.077, 0.732, 0.4]}, pose: [-0.409, -0.136]}
  - {shape: {box: [0.077, 0.218, 0.4]}, pose: [0.858, -0.801]}
  - {shape: {box: [0.077, 0.787, 0.4]}, pose: [0.858, -0.163]}
  - {shape: {box: [0.077, 0.537, 0.4]}, pose: [2.255, -0.641]}
  - {shape: {box: [0.077, 0.468, 0.4]}, pose: [2.255, -0.004]}
  - {shape: {box: [0.919, 0.100, 0.4]}, pose: [-2.994, 0.180]}
  - {shape: {box: [0.205, 0.100, 0.4]}, pose: [-2.176, 0.180]}
  - {shape: {box: [0.595, 0.100, 0.4]}, pose: [-1.699, 0.180]}
  - {shape: {box: [0.699, 0.100, 0.4]}, pose: [-0.796, 0.180]}
  - {shape: {box: [0.540, 0.100, 0.4]}, pose: [-0.100, 0.180]}
  - {shape: {box: [0.394, 0.100, 0.4]}, pose: [0.623, 0.180]}
  - {shape: {box: [0.910, 0.100, 0.4]}, pose: [1.352, 0.180]}
  - {shape: {box: [0.154, 0.100, 0.4]}, pose: [2.140, 0.180]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [2.585, 0.180]}
  - {shape: {box: [0.322, 0.100, 0.4]}, pose: [3.293, 0.180]}
