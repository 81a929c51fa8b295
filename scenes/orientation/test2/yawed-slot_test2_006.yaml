# yawed-slot_test2_006: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 86 yaw step(s) of 2.5 deg (grid 0.020 m, 1771072 nodes expanded)
# needs a turn: the goal yaw -1.533 rad is 1.999 rad from the start yaw 0.466 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000013: agent_radius=0.250 shape=stick aspect=3 object=0.705x0.235 walls=1 clearance=0.021 gap=0.542 slot=0.295 wall_thickness=0.405 yaw=0.466 goal_yaw=-1.533 yaw_tolerance=0.200
name: yawed-slot_test2_006
bounds: [-2.362, -1.475, 2.362, 1.475]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-1.422, -0.169]
object:
  shape: {box: [0.705, 0.235, 0.200]}
  start: [-0.768, -0.569, 0.466]
goal: {center: [1.419, -0.731], size: [0.300, 0.300], yaw: -1.533, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.405, 1.310, 0.4]}, pose: [0.070, -0.820]}
  - {shape: {box: [0.405, 0.404, 0.4]}, pose: [0.070, 0.333]}
  - {shape: {box: [0.276, 0.100, 0.4]}, pose: [-2.224, 0.485]}
  - {shape: {box: [1.412, 0.100, 0.4]}, pose: [-0.838, 0.485]}
  - {shape: {box: [0.670, 0.100, 0.4]}, pose: [0.607, 0.485]}
  - {shape: {box: [0.878, 0.100, 0.4]}, pose: [1.923, 0.485]}
