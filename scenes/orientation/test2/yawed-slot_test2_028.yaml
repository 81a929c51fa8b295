# yawed-slot_test2_028: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 81 yaw step(s) of 2.5 deg (grid 0.020 m, 994733 nodes expanded)
# needs a turn: the goal yaw -1.779 rad is 1.857 rad from the start yaw 0.078 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000047: agent_radius=0.190 shape=stick aspect=4 object=0.752x0.188 walls=2 clearance=0.040 gap=0.460 slot=0.248 wall_thickness=0.452 yaw=0.078 goal_yaw=-1.779 yaw_tolerance=0.200
name: yawed-slot_test2_028
bounds: [-3.587, -1.150, 3.587, 1.150]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-2.835, -0.242]
object:
  shape: {box: [0.752, 0.188, 0.200]}
  start: [-1.963, -0.792, 0.078]
goal: {center: [2.437, -0.241], size: [0.300, 0.300], yaw: -1.779, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.452, 0.523, 0.4]}, pose: [-1.261, -0.888]}
  - {shape: {box: [0.452, 0.809, 0.4]}, pose: [-1.261, 0.026]}
  - {shape: {box: [0.452, 0.475, 0.4]}, pose: [1.251, -0.912]}
  - {shape: {box: [0.452, 0.857, 0.4]}, pose: [1.251, 0.002]}
  - {shape: {box: [0.273, 0.100, 0.4]}, pose: [-3.450, 0.380]}
  - {shape: {box: [1.367, 0.100, 0.4]}, pose: [-2.170, 0.380]}
  - {shape: {box: [0.303, 0.100, 0.4]}, pose: [-0.883, 0.380]}
  - {shape: {box: [1.297, 0.100, 0.4]}, pose: [0.377, 0.380]}
  - {shape: {box: [0.850, 0.100, 0.4]}, pose: [1.902, 0.380]}
  - {shape: {box: [0.800, 0.100, 0.4]}, pose: [3.187, 0.380]}
