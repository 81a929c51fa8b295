# yawed-serpentine_test_014: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.451 rad is 2.509 rad from the start yaw -2.058 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000018: agent_radius=0.180 corridor=1.39 cell=0.500 shape=stick aspect=5 object=0.066x0.330 corners=13 run=3 yaw=-2.058 goal_yaw=0.451 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #######..#
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   #.########
#   #..#######
#   #.......##
#   ######..##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   #.########
#   #..#######
#   #.......##
#   ######..##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   #.########
#   #..#######
#   #.......##
#   ######..##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   ##########
name: yawed-serpentine_test_014_2dof
bounds: [-2.500, -8.000, 2.500, 8.000]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.250, -7.250]
object:
  shape: {box: [0.066, 0.330, 0.200]}
  start: [-1.250, -6.750, -2.058]
goal: {center: [1.250, 7.250], size: [0.300, 0.300], yaw: 0.451, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.000, 0.500, 0.4]}, pose: [0.000, -7.750]}
  - {shape: {box: [0.500, 1.000, 0.4]}, pose: [-2.250, -7.000]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, -7.250]}
  - {shape: {box: [1.000, 2.500, 0.4]}, pose: [2.000, -5.750]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, -6.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [-0.750, -5.750]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, -5.250]}
  - {shape: {box: [0.500, 2.500, 0.4]}, pose: [-2.250, -3.750]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, -4.250]}
  - {shape: {box: [4.000, 0.500, 0.4]}, pose: [0.500, -3.750]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, -3.250]}
  - {shape: {box: [1.000, 2.500, 0.4]}, pose: [2.000, -1.750]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, -2.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [-0.750, -1.750]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, -1.250]}
  - {shape: {box: [0.500, 2.500, 0.4]}, pose: [-2.250, 0.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, -0.250]}
  - {shape: {box: [4.000, 0.500, 0.4]}, pose: [0.500, 0.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, 0.750]}
  - {shape: {box: [1.000, 2.500, 0.4]}, pose: [2.000, 2.250]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, 1.750]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [-0.750, 2.250]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, 2.750]}
  - {shape: {box: [0.500, 2.500, 0.4]}, pose: [-2.250, 4.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, 3.750]}
  - {shape: {box: [4.000, 0.500, 0.4]}, pose: [0.500, 4.250]}
  - {shape: {box: [3.500, 0.500, 0.4]}, pose: [0.750, 4.750]}
  - {shape: {box: [1.000, 1.500, 0.4]}, pose: [2.000, 5.750]}
  - {shape: {box: [3.000, 0.500, 0.4]}, pose: [-1.000, 5.750]}
  - {shape: {box: [3.500, 1.500, 0.4]}, pose: [-0.750, 6.750]}
  - {shape: {box: [0.500, 1.000, 0.4]}, pose: [2.250, 7.000]}
  - {shape: {box: [5.000, 0.500, 0.4]}, pose: [0.000, 7.750]}
