# yawed-slot_test_004: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.25, 131 yaw step(s) of 2.5 deg (grid 0.020 m, 5431377 nodes expanded)
# needs a turn: the goal yaw 0.615 rad is 1.088 rad from the start yaw 1.703 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000017: agent_radius=0.160 shape=stick aspect=4 object=0.498x0.125 walls=4 clearance=0.039 gap=0.398 slot=0.185 wall_thickness=0.198 yaw=1.703 goal_yaw=0.615 yaw_tolerance=0.200
name: yawed-slot_test_004
bounds: [-4.366, -1.270, 4.366, 1.270]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-3.102, -0.608]
object:
  shape: {box: [0.498, 0.125, 0.200]}
  start: [-3.410, -0.024, 1.703]
goal: {center: [3.071, -0.851], size: [0.300, 0.300], yaw: 0.615, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.198, 1.274, 0.4]}, pose: [-2.787, -0.633]}
  - {shape: {box: [0.198, 0.381, 0.4]}, pose: [-2.787, 0.380]}
  - {shape: {box: [0.198, 0.898, 0.4]}, pose: [-1.109, -0.821]}
  - {shape: {box: [0.198, 0.757, 0.4]}, pose: [-1.109, 0.192]}
  - {shape: {box: [0.198, 1.018, 0.4]}, pose: [0.679, -0.761]}
  - {shape: {box: [0.198, 0.637, 0.4]}, pose: [0.679, 0.252]}
  - {shape: {box: [0.198, 1.298, 0.4]}, pose: [2.657, -0.621]}
  - {shape: {box: [0.198, 0.357, 0.4]}, pose: [2.657, 0.392]}
  - {shape: {box: [0.948, 0.100, 0.4]}, pose: [-3.892, 0.520]}
  - {shape: {box: [0.134, 0.100, 0.4]}, pose: [-2.953, 0.520]}
  - {shape: {box: [0.418, 0.100, 0.4]}, pose: [-2.479, 0.520]}
  - {shape: {box: [0.664, 0.100, 0.4]}, pose: [-1.540, 0.520]}
  - {shape: {box: [0.418, 0.100, 0.4]}, pose: [-0.801, 0.520]}
  - {shape: {box: [0.774, 0.100, 0.4]}, pose: [0.193, 0.520]}
  - {shape: {box: [0.173, 0.100, 0.4]}, pose: [0.864, 0.520]}
  - {shape: {box: [1.209, 0.100, 0.4]}, pose: [1.953, 0.520]}
  - {shape: {box: [0.841, 0.100, 0.4]}, pose: [3.176, 0.520]}
  - {shape: {box: [0.371, 0.100, 0.4]}, pose: [4.181, 0.520]}
