# yawed-slot_test3_007: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 80 yaw step(s) of 2.5 deg (grid 0.020 m, 2713645 nodes expanded)
# needs a turn: the goal yaw -1.083 rad is 3.063 rad from the start yaw 1.980 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000010: agent_radius=0.140 shape=stick aspect=3 object=0.528x0.176 walls=4 clearance=0.025 gap=0.330 slot=0.236 wall_thickness=0.228 yaw=1.980 goal_yaw=-1.083 yaw_tolerance=0.200
name: yawed-slot_test3_007
bounds: [-4.431, -1.240, 4.431, 1.240]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-3.846, -0.436]
object:
  shape: {box: [0.528, 0.176, 0.200]}
  start: [-3.250, -0.542, 1.980]
goal: {center: [3.592, 0.191], size: [0.300, 0.300], yaw: -1.083, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.228, 0.726, 0.4]}, pose: [-2.697, -0.877]}
  - {shape: {box: [0.228, 0.848, 0.4]}, pose: [-2.697, 0.146]}
  - {shape: {box: [0.228, 1.227, 0.4]}, pose: [-0.879, -0.627]}
  - {shape: {box: [0.228, 0.347, 0.4]}, pose: [-0.879, 0.397]}
  - {shape: {box: [0.228, 0.698, 0.4]}, pose: [0.959, -0.891]}
  - {shape: {box: [0.228, 0.876, 0.4]}, pose: [0.959, 0.132]}
  - {shape: {box: [0.228, 0.987, 0.4]}, pose: [2.707, -0.746]}
  - {shape: {box: [0.228, 0.587, 0.4]}, pose: [2.707, 0.276]}
  - {shape: {box: [1.014, 0.100, 0.4]}, pose: [-3.924, 0.520]}
  - {shape: {box: [0.276, 0.100, 0.4]}, pose: [-2.949, 0.520]}
  - {shape: {box: [0.610, 0.100, 0.4]}, pose: [-2.278, 0.520]}
  - {shape: {box: [0.650, 0.100, 0.4]}, pose: [-1.318, 0.520]}
  - {shape: {box: [0.560, 0.100, 0.4]}, pose: [-0.485, 0.520]}
  - {shape: {box: [0.720, 0.100, 0.4]}, pose: [0.485, 0.520]}
  - {shape: {box: [0.791, 0.100, 0.4]}, pose: [1.468, 0.520]}
  - {shape: {box: [0.399, 0.100, 0.4]}, pose: [2.394, 0.520]}
  - {shape: {box: [1.184, 0.100, 0.4]}, pose: [3.413, 0.520]}
  - {shape: {box: [0.096, 0.100, 0.4]}, pose: [4.383, 0.520]}
