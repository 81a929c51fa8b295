# yawed-slot_dev_007: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 1233434 nodes expanded)
# needs a turn: the goal yaw -1.540 rad is 1.717 rad from the start yaw 0.177 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 10: agent_radius=0.110 shape=stick aspect=4 object=0.435x0.109 walls=3 clearance=0.033 gap=0.286 slot=0.169 wall_thickness=0.135 yaw=0.177 goal_yaw=-1.540 yaw_tolerance=0.200
name: yawed-slot_dev_007
bounds: [-3.018, -0.920, 3.018, 0.920]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.470, -0.398]
object:
  shape: {box: [0.435, 0.109, 0.200]}
  start: [-2.508, -0.629, 0.177]
goal: {center: [2.619, -0.498], size: [0.300, 0.300], yaw: -1.540, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.135, 0.143, 0.4]}, pose: [-1.400, -0.849]}
  - {shape: {box: [0.135, 0.959, 0.4]}, pose: [-1.400, -0.129]}
  - {shape: {box: [0.135, 0.382, 0.4]}, pose: [0.085, -0.729]}
  - {shape: {box: [0.135, 0.720, 0.4]}, pose: [0.085, -0.010]}
  - {shape: {box: [0.135, 0.577, 0.4]}, pose: [1.420, -0.632]}
  - {shape: {box: [0.135, 0.524, 0.4]}, pose: [1.420, 0.088]}
  - {shape: {box: [0.527, 0.100, 0.4]}, pose: [-2.754, 0.300]}
  - {shape: {box: [0.737, 0.100, 0.4]}, pose: [-1.836, 0.300]}
  - {shape: {box: [0.998, 0.100, 0.4]}, pose: [-0.833, 0.300]}
  - {shape: {box: [0.066, 0.100, 0.4]}, pose: [-0.016, 0.300]}
  - {shape: {box: [0.631, 0.100, 0.4]}, pose: [0.468, 0.300]}
  - {shape: {box: [0.283, 0.100, 0.4]}, pose: [1.211, 0.300]}
  - {shape: {box: [0.159, 0.100, 0.4]}, pose: [1.567, 0.300]}
  - {shape: {box: [1.085, 0.100, 0.4]}, pose: [2.475, 0.300]}
