# yawed-slot_dev_027: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 1449610 nodes expanded)
# needs a turn: the goal yaw 0.870 rad is 0.418 rad from the start yaw 1.288 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 49: agent_radius=0.140 shape=stick aspect=5 object=0.644x0.129 walls=3 clearance=0.035 gap=0.350 slot=0.189 wall_thickness=0.344 yaw=1.288 goal_yaw=0.870 yaw_tolerance=0.200
name: yawed-slot_dev_027
bounds: [-4.001, -1.050, 4.001, 1.050]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-3.566, 0.093]
object:
  shape: {box: [0.644, 0.129, 0.200]}
  start: [-3.080, -0.558, 1.288]
goal: {center: [2.508, -0.084], size: [0.300, 0.300], yaw: 0.870, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.344, 0.460, 0.4]}, pose: [-2.279, -0.820]}
  - {shape: {box: [0.344, 0.802, 0.4]}, pose: [-2.279, -0.001]}
  - {shape: {box: [0.344, 0.625, 0.4]}, pose: [-0.345, -0.737]}
  - {shape: {box: [0.344, 0.636, 0.4]}, pose: [-0.345, 0.082]}
  - {shape: {box: [0.344, 0.974, 0.4]}, pose: [1.889, -0.563]}
  - {shape: {box: [0.344, 0.288, 0.4]}, pose: [1.889, 0.256]}
  - {shape: {box: [0.821, 0.100, 0.4]}, pose: [-3.591, 0.350]}
  - {shape: {box: [0.379, 0.100, 0.4]}, pose: [-2.641, 0.350]}
  - {shape: {box: [0.214, 0.100, 0.4]}, pose: [-2.000, 0.350]}
  - {shape: {box: [1.026, 0.100, 0.4]}, pose: [-1.030, 0.350]}
  - {shape: {box: [0.590, 0.100, 0.4]}, pose: [0.122, 0.350]}
  - {shape: {box: [0.950, 0.100, 0.4]}, pose: [1.242, 0.350]}
  - {shape: {box: [0.844, 0.100, 0.4]}, pose: [2.483, 0.350]}
  - {shape: {box: [0.746, 0.100, 0.4]}, pose: [3.628, 0.350]}
