# yawed-slot_test2_016: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 2469613 nodes expanded)
# needs a turn: the goal yaw 1.278 rad is 0.581 rad from the start yaw 0.697 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000030: agent_radius=0.220 shape=stick aspect=2 object=0.545x0.273 walls=3 clearance=0.027 gap=0.494 slot=0.333 wall_thickness=0.245 yaw=0.697 goal_yaw=1.278 yaw_tolerance=0.200
name: yawed-slot_test2_016
bounds: [-4.317, -1.495, 4.317, 1.495]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-3.893, 0.178]
object:
  shape: {box: [0.545, 0.273, 0.200]}
  start: [-2.947, -0.013, 0.697]
goal: {center: [3.179, -0.473], size: [0.300, 0.300], yaw: 1.278, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.245, 1.014, 0.4]}, pose: [-2.425, -0.988]}
  - {shape: {box: [0.245, 0.842, 0.4]}, pose: [-2.425, 0.274]}
  - {shape: {box: [0.245, 0.412, 0.4]}, pose: [-0.230, -1.289]}
  - {shape: {box: [0.245, 1.445, 0.4]}, pose: [-0.230, -0.027]}
  - {shape: {box: [0.245, 0.735, 0.4]}, pose: [2.235, -1.128]}
  - {shape: {box: [0.245, 1.122, 0.4]}, pose: [2.235, 0.134]}
  - {shape: {box: [0.307, 0.100, 0.4]}, pose: [-4.164, 0.645]}
  - {shape: {box: [0.969, 0.100, 0.4]}, pose: [-3.032, 0.645]}
  - {shape: {box: [0.452, 0.100, 0.4]}, pose: [-2.076, 0.645]}
  - {shape: {box: [1.004, 0.100, 0.4]}, pose: [-0.854, 0.645]}
  - {shape: {box: [0.094, 0.100, 0.4]}, pose: [-0.061, 0.645]}
  - {shape: {box: [1.632, 0.100, 0.4]}, pose: [1.296, 0.645]}
  - {shape: {box: [0.788, 0.100, 0.4]}, pose: [2.752, 0.645]}
  - {shape: {box: [0.678, 0.100, 0.4]}, pose: [3.978, 0.645]}
