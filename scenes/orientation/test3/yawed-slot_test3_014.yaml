# yawed-slot_test3_014: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 67 yaw step(s) of 2.5 deg (grid 0.020 m, 1774203 nodes expanded)
# needs a turn: the goal yaw 2.233 rad is 2.272 rad from the start yaw -0.039 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000025: agent_radius=0.210 shape=stick aspect=5 object=0.762x0.152 walls=1 clearance=0.039 gap=0.498 slot=0.212 wall_thickness=0.462 yaw=-0.039 goal_yaw=2.233 yaw_tolerance=0.200
name: yawed-slot_test3_014
bounds: [-2.501, -1.480, 2.501, 1.480]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.184, -0.703]
object:
  shape: {box: [0.762, 0.152, 0.200]}
  start: [-0.686, -1.238, -0.039]
goal: {center: [1.532, -0.646], size: [0.300, 0.300], yaw: 2.233, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.462, 0.805, 0.4]}, pose: [0.010, -1.077]}
  - {shape: {box: [0.462, 1.053, 0.4]}, pose: [0.010, 0.063]}
  - {shape: {box: [0.502, 0.100, 0.4]}, pose: [-2.250, 0.540]}
  - {shape: {box: [1.280, 0.100, 0.4]}, pose: [-0.861, 0.540]}
  - {shape: {box: [0.477, 0.100, 0.4]}, pose: [0.480, 0.540]}
  - {shape: {box: [1.285, 0.100, 0.4]}, pose: [1.858, 0.540]}
