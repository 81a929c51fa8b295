# yawed-slot_test2_020: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 958188 nodes expanded)
# needs a turn: the goal yaw -1.269 rad is 1.731 rad from the start yaw -3.000 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000035: agent_radius=0.210 shape=stick aspect=3 object=0.647x0.216 walls=1 clearance=0.041 gap=0.502 slot=0.276 wall_thickness=0.347 yaw=-3.000 goal_yaw=-1.269 yaw_tolerance=0.200
name: yawed-slot_test2_020
bounds: [-2.034, -1.350, 2.034, 1.350]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-0.470, -1.112]
object:
  shape: {box: [0.647, 0.216, 0.200]}
  start: [-1.219, 0.144, -3.000]
goal: {center: [0.639, -0.335], size: [0.300, 0.300], yaw: -1.269, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.347, 0.397, 0.4]}, pose: [-0.020, -1.151]}
  - {shape: {box: [0.347, 1.127, 0.4]}, pose: [-0.020, -0.114]}
  - {shape: {box: [1.078, 0.100, 0.4]}, pose: [-1.494, 0.400]}
  - {shape: {box: [0.260, 0.100, 0.4]}, pose: [-0.324, 0.400]}
  - {shape: {box: [0.870, 0.100, 0.4]}, pose: [0.588, 0.400]}
  - {shape: {box: [0.508, 0.100, 0.4]}, pose: [1.780, 0.400]}
