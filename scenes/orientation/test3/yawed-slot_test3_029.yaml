# yawed-slot_test3_029: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.25, 81 yaw step(s) of 2.5 deg (grid 0.020 m, 3788546 nodes expanded)
# needs a turn: the goal yaw 1.325 rad is 1.203 rad from the start yaw 0.122 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000047: agent_radius=0.210 shape=stick aspect=5 object=0.725x0.145 walls=3 clearance=0.046 gap=0.512 slot=0.205 wall_thickness=0.425 yaw=0.122 goal_yaw=1.325 yaw_tolerance=0.200
name: yawed-slot_test3_029
bounds: [-4.702, -1.235, 4.702, 1.235]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-3.829, -0.737]
object:
  shape: {box: [0.725, 0.145, 0.200]}
  start: [-3.302, -0.012, 0.122]
goal: {center: [3.507, -0.700], size: [0.300, 0.300], yaw: 1.325, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.425, 1.232, 0.4]}, pose: [-2.480, -0.619]}
  - {shape: {box: [0.425, 0.383, 0.4]}, pose: [-2.480, 0.393]}
  - {shape: {box: [0.425, 0.903, 0.4]}, pose: [0.075, -0.783]}
  - {shape: {box: [0.425, 0.712, 0.4]}, pose: [0.075, 0.229]}
  - {shape: {box: [0.425, 0.686, 0.4]}, pose: [2.570, -0.892]}
  - {shape: {box: [0.425, 0.928, 0.4]}, pose: [2.570, 0.121]}
  - {shape: {box: [0.416, 0.100, 0.4]}, pose: [-4.494, 0.535]}
  - {shape: {box: [1.082, 0.100, 0.4]}, pose: [-3.233, 0.535]}
  - {shape: {box: [1.429, 0.100, 0.4]}, pose: [-1.553, 0.535]}
  - {shape: {box: [0.189, 0.100, 0.4]}, pose: [-0.232, 0.535]}
  - {shape: {box: [1.355, 0.100, 0.4]}, pose: [0.965, 0.535]}
  - {shape: {box: [0.203, 0.100, 0.4]}, pose: [2.256, 0.535]}
  - {shape: {box: [0.555, 0.100, 0.4]}, pose: [3.060, 0.535]}
  - {shape: {box: [0.853, 0.100, 0.4]}, pose: [4.276, 0.535]}
