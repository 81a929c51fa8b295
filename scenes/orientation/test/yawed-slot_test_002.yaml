# yawed-slot_test_002: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.25, 70 yaw step(s) of 2.5 deg (grid 0.020 m, 1813065 nodes expanded)
# needs a turn: the goal yaw -2.446 rad is 2.175 rad from the start yaw -0.271 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000008: agent_radius=0.210 shape=stick aspect=5 object=0.692x0.138 walls=2 clearance=0.045 gap=0.510 slot=0.198 wall_thickness=0.392 yaw=-0.271 goal_yaw=-2.446 yaw_tolerance=0.200
name: yawed-slot_test_002
bounds: [-3.432, -1.210, 3.432, 1.210]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-3.191, -0.025]
object:
  shape: {box: [0.692, 0.138, 0.200]}
  start: [-1.764, 0.125, -0.271]
goal: {center: [2.346, -0.931], size: [0.300, 0.300], yaw: -2.446, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.392, 0.662, 0.4]}, pose: [-1.166, -0.879]}
  - {shape: {box: [0.392, 0.930, 0.4]}, pose: [-1.166, 0.115]}
  - {shape: {box: [0.392, 0.461, 0.4]}, pose: [1.256, -0.979]}
  - {shape: {box: [0.392, 1.131, 0.4]}, pose: [1.256, 0.014]}
  - {shape: {box: [1.107, 0.100, 0.4]}, pose: [-2.878, 0.530]}
  - {shape: {box: [0.453, 0.100, 0.4]}, pose: [-1.588, 0.530]}
  - {shape: {box: [0.364, 0.100, 0.4]}, pose: [-0.788, 0.530]}
  - {shape: {box: [1.156, 0.100, 0.4]}, pose: [0.482, 0.530]}
  - {shape: {box: [0.727, 0.100, 0.4]}, pose: [1.816, 0.530]}
  - {shape: {box: [0.743, 0.100, 0.4]}, pose: [3.061, 0.530]}
