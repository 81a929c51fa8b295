# yawed-slot_test_009: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 83 yaw step(s) of 2.5 deg (grid 0.020 m, 1014870 nodes expanded)
# needs a turn: no
# yawed-slot seed 1000025: agent_radius=0.110 shape=stick aspect=4 object=0.451x0.113 walls=2 clearance=0.049 gap=0.318 slot=0.173 wall_thickness=0.151 yaw=2.696 goal_yaw=2.763 yaw_tolerance=0.200
name: yawed-slot_test_009
bounds: [-2.336, -0.955, 2.336, 0.955]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-1.158, 0.027]
object:
  shape: {box: [0.451, 0.113, 0.200]}
  start: [-1.734, 0.080, 2.696]
goal: {center: [1.953, -0.406], size: [0.300, 0.300], yaw: 2.763, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.151, 0.672, 0.4]}, pose: [-0.680, -0.619]}
  - {shape: {box: [0.151, 0.465, 0.4]}, pose: [-0.680, 0.123]}
  - {shape: {box: [0.151, 0.462, 0.4]}, pose: [0.760, -0.724]}
  - {shape: {box: [0.151, 0.675, 0.4]}, pose: [0.760, 0.017]}
  - {shape: {box: [0.123, 0.100, 0.4]}, pose: [-2.274, 0.305]}
  - {shape: {box: [1.139, 0.100, 0.4]}, pose: [-1.325, 0.305]}
  - {shape: {box: [0.781, 0.100, 0.4]}, pose: [-0.214, 0.305]}
  - {shape: {box: [0.191, 0.100, 0.4]}, pose: [0.590, 0.305]}
  - {shape: {box: [0.426, 0.100, 0.4]}, pose: [1.049, 0.305]}
  - {shape: {box: [0.756, 0.100, 0.4]}, pose: [1.958, 0.305]}
