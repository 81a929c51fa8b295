# yawed-slot_test2_008: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 117 yaw step(s) of 2.5 deg (grid 0.020 m, 6422590 nodes expanded)
# needs a turn: the goal yaw -3.005 rad is 1.004 rad from the start yaw -2.001 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000017: agent_radius=0.170 shape=stick aspect=3 object=0.633x0.211 walls=4 clearance=0.016 gap=0.372 slot=0.271 wall_thickness=0.333 yaw=-2.001 goal_yaw=-3.005 yaw_tolerance=0.200
name: yawed-slot_test2_008
bounds: [-5.301, -1.290, 5.301, 1.290]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-4.863, -0.555]
object:
  shape: {box: [0.633, 0.211, 0.200]}
  start: [-3.958, -0.379, -2.001]
goal: {center: [4.120, -0.947], size: [0.300, 0.300], yaw: -3.005, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.333, 1.238, 0.4]}, pose: [-3.304, -0.671]}
  - {shape: {box: [0.333, 0.292, 0.4]}, pose: [-3.304, 0.364]}
  - {shape: {box: [0.333, 1.145, 0.4]}, pose: [-0.891, -0.718]}
  - {shape: {box: [0.333, 0.385, 0.4]}, pose: [-0.891, 0.318]}
  - {shape: {box: [0.333, 0.875, 0.4]}, pose: [1.172, -0.852]}
  - {shape: {box: [0.333, 0.654, 0.4]}, pose: [1.172, 0.183]}
  - {shape: {box: [0.333, 0.431, 0.4]}, pose: [3.425, -1.074]}
  - {shape: {box: [0.333, 1.098, 0.4]}, pose: [3.425, -0.039]}
  - {shape: {box: [0.902, 0.100, 0.4]}, pose: [-4.850, 0.460]}
  - {shape: {box: [0.556, 0.100, 0.4]}, pose: [-3.749, 0.460]}
  - {shape: {box: [0.135, 0.100, 0.4]}, pose: [-3.071, 0.460]}
  - {shape: {box: [1.573, 0.100, 0.4]}, pose: [-1.845, 0.460]}
  - {shape: {box: [0.458, 0.100, 0.4]}, pose: [-0.496, 0.460]}
  - {shape: {box: [0.900, 0.100, 0.4]}, pose: [0.555, 0.460]}
  - {shape: {box: [0.869, 0.100, 0.4]}, pose: [1.773, 0.460]}
  - {shape: {box: [0.679, 0.100, 0.4]}, pose: [2.918, 0.460]}
  - {shape: {box: [0.918, 0.100, 0.4]}, pose: [4.050, 0.460]}
  - {shape: {box: [0.420, 0.100, 0.4]}, pose: [5.091, 0.460]}
