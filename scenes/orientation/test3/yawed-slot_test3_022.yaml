# yawed-slot_test3_022: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.25, 60 yaw step(s) of 2.5 deg (grid 0.020 m, 5206550 nodes expanded)
# needs a turn: the goal yaw -0.626 rad is 1.924 rad from the start yaw 1.298 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000035: agent_radius=0.220 shape=stick aspect=5 object=0.580x0.116 walls=3 clearance=0.034 gap=0.508 slot=0.176 wall_thickness=0.280 yaw=1.298 goal_yaw=-0.626 yaw_tolerance=0.200
name: yawed-slot_test3_022
bounds: [-4.490, -1.280, 4.490, 1.280]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-3.328, -0.849]
object:
  shape: {box: [0.580, 0.116, 0.200]}
  start: [-3.681, -0.132, 1.298]
goal: {center: [3.101, -0.015], size: [0.300, 0.300], yaw: -0.626, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.280, 1.334, 0.4]}, pose: [-2.260, -0.613]}
  - {shape: {box: [0.280, 0.370, 0.4]}, pose: [-2.260, 0.415]}
  - {shape: {box: [0.280, 0.548, 0.4]}, pose: [0.190, -1.006]}
  - {shape: {box: [0.280, 1.156, 0.4]}, pose: [0.190, 0.022]}
  - {shape: {box: [0.280, 0.249, 0.4]}, pose: [2.520, -1.155]}
  - {shape: {box: [0.280, 1.455, 0.4]}, pose: [2.520, -0.127]}
  - {shape: {box: [1.465, 0.100, 0.4]}, pose: [-3.758, 0.550]}
  - {shape: {box: [0.117, 0.100, 0.4]}, pose: [-2.459, 0.550]}
  - {shape: {box: [0.775, 0.100, 0.4]}, pose: [-1.733, 0.550]}
  - {shape: {box: [0.887, 0.100, 0.4]}, pose: [-0.394, 0.550]}
  - {shape: {box: [1.305, 0.100, 0.4]}, pose: [0.982, 0.550]}
  - {shape: {box: [0.237, 0.100, 0.4]}, pose: [2.261, 0.550]}
  - {shape: {box: [1.137, 0.100, 0.4]}, pose: [3.229, 0.550]}
  - {shape: {box: [0.185, 0.100, 0.4]}, pose: [4.398, 0.550]}
