# yawed-slot_dev_022: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 54 yaw step(s) of 2.5 deg (grid 0.020 m, 1598286 nodes expanded)
# needs a turn: the goal yaw -0.681 rad is 0.629 rad from the start yaw -0.052 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 44: agent_radius=0.150 shape=stick aspect=4 object=0.539x0.135 walls=1 clearance=0.043 gap=0.386 slot=0.195 wall_thickness=0.239 yaw=-0.052 goal_yaw=-0.681 yaw_tolerance=0.200
name: yawed-slot_dev_022
bounds: [-1.829, -1.110, 1.829, 1.110]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-0.506, -0.607]
object:
  shape: {box: [0.539, 0.135, 0.200]}
  start: [-0.937, -0.254, -0.052]
goal: {center: [1.425, -0.196], size: [0.300, 0.300], yaw: -0.681, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.239, 0.365, 0.4]}, pose: [0.220, -0.928]}
  - {shape: {box: [0.239, 1.121, 0.4]}, pose: [0.220, 0.010]}
  - {shape: {box: [0.593, 0.100, 0.4]}, pose: [-1.533, 0.520]}
  - {shape: {box: [0.951, 0.100, 0.4]}, pose: [-0.375, 0.520]}
  - {shape: {box: [0.400, 0.100, 0.4]}, pose: [0.539, 0.520]}
  - {shape: {box: [0.704, 0.100, 0.4]}, pose: [1.478, 0.520]}
