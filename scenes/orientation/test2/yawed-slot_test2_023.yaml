# yawed-slot_test2_023: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 9 yaw step(s) of 2.5 deg (grid 0.020 m, 1049583 nodes expanded)
# needs a turn: the goal yaw -2.254 rad is 0.574 rad from the start yaw -1.680 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000041: agent_radius=0.180 shape=stick aspect=3 object=0.452x0.151 walls=1 clearance=0.019 gap=0.398 slot=0.211 wall_thickness=0.152 yaw=-1.680 goal_yaw=-2.254 yaw_tolerance=0.200
name: yawed-slot_test2_023
bounds: [-1.826, -1.325, 1.826, 1.325]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-1.111, -0.706]
object:
  shape: {box: [0.452, 0.151, 0.200]}
  start: [-0.541, 0.061, -1.680]
goal: {center: [1.194, -0.447], size: [0.300, 0.300], yaw: -2.254, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.152, 1.038, 0.4]}, pose: [-0.140, -0.806]}
  - {shape: {box: [0.152, 0.552, 0.4]}, pose: [-0.140, 0.199]}
  - {shape: {box: [0.788, 0.100, 0.4]}, pose: [-1.432, 0.425]}
  - {shape: {box: [0.424, 0.100, 0.4]}, pose: [-0.428, 0.425]}
  - {shape: {box: [1.024, 0.100, 0.4]}, pose: [0.448, 0.425]}
  - {shape: {box: [0.468, 0.100, 0.4]}, pose: [1.592, 0.425]}
