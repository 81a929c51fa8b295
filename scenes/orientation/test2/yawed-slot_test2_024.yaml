# yawed-slot_test2_024: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 1253711 nodes expanded)
# needs a turn: the goal yaw -1.480 rad is 1.451 rad from the start yaw -2.931 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000042: agent_radius=0.120 shape=stick aspect=4 object=0.539x0.135 walls=3 clearance=0.025 gap=0.290 slot=0.195 wall_thickness=0.239 yaw=-2.931 goal_yaw=-1.480 yaw_tolerance=0.200
name: yawed-slot_test2_024
bounds: [-3.409, -0.885, 3.409, 0.885]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-2.264, -0.573]
object:
  shape: {box: [0.539, 0.135, 0.200]}
  start: [-2.542, -0.101, -2.931]
goal: {center: [2.550, -0.045], size: [0.300, 0.300], yaw: -1.480, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.239, 0.455, 0.4]}, pose: [-1.899, -0.658]}
  - {shape: {box: [0.239, 0.561, 0.4]}, pose: [-1.899, 0.045]}
  - {shape: {box: [0.239, 0.664, 0.4]}, pose: [0.010, -0.553]}
  - {shape: {box: [0.239, 0.351, 0.4]}, pose: [0.010, 0.150]}
  - {shape: {box: [0.239, 0.243, 0.4]}, pose: [1.669, -0.764]}
  - {shape: {box: [0.239, 0.773, 0.4]}, pose: [1.669, -0.061]}
  - {shape: {box: [1.037, 0.100, 0.4]}, pose: [-2.890, 0.275]}
  - {shape: {box: [0.063, 0.100, 0.4]}, pose: [-2.050, 0.275]}
  - {shape: {box: [0.694, 0.100, 0.4]}, pose: [-1.433, 0.275]}
  - {shape: {box: [0.686, 0.100, 0.4]}, pose: [-0.453, 0.275]}
  - {shape: {box: [0.622, 0.100, 0.4]}, pose: [0.441, 0.275]}
  - {shape: {box: [0.508, 0.100, 0.4]}, pose: [1.296, 0.275]}
  - {shape: {box: [0.819, 0.100, 0.4]}, pose: [2.198, 0.275]}
  - {shape: {box: [0.511, 0.100, 0.4]}, pose: [3.153, 0.275]}
