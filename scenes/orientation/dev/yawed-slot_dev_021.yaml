# yawed-slot_dev_021: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 147 yaw step(s) of 2.5 deg (grid 0.020 m, 2382810 nodes expanded)
# needs a turn: the goal yaw -1.187 rad is 1.259 rad from the start yaw 0.072 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 42: agent_radius=0.190 shape=stick aspect=5 object=0.689x0.138 walls=2 clearance=0.025 gap=0.430 slot=0.198 wall_thickness=0.389 yaw=0.072 goal_yaw=-1.187 yaw_tolerance=0.200
name: yawed-slot_dev_021
bounds: [-3.474, -1.090, 3.474, 1.090]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-3.193, -0.261]
object:
  shape: {box: [0.689, 0.138, 0.200]}
  start: [-2.092, -0.773, 0.072]
goal: {center: [2.037, -0.545], size: [0.300, 0.300], yaw: -1.187, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.389, 0.318, 0.4]}, pose: [-1.120, -0.931]}
  - {shape: {box: [0.389, 1.044, 0.4]}, pose: [-1.120, -0.052]}
  - {shape: {box: [0.389, 0.666, 0.4]}, pose: [1.089, -0.757]}
  - {shape: {box: [0.389, 0.696, 0.4]}, pose: [1.089, 0.122]}
  - {shape: {box: [1.468, 0.100, 0.4]}, pose: [-2.740, 0.420]}
  - {shape: {box: [0.262, 0.100, 0.4]}, pose: [-1.445, 0.420]}
  - {shape: {box: [1.131, 0.100, 0.4]}, pose: [-0.360, 0.420]}
  - {shape: {box: [0.259, 0.100, 0.4]}, pose: [0.765, 0.420]}
  - {shape: {box: [1.655, 0.100, 0.4]}, pose: [2.111, 0.420]}
  - {shape: {box: [0.105, 0.100, 0.4]}, pose: [3.421, 0.420]}
