# yawed-serpentine_test3_010: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.321 rad is 2.578 rad from the start yaw 2.257 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000015: agent_radius=0.240 corridor=1.32 cell=0.634 shape=ell object=0.412x0.412 corners=9 run=3 yaw=2.257 goal_yaw=-0.321 yaw_tolerance=0.200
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
#   ##########
name: yawed-serpentine_test3_010_2dof
bounds: [-3.170, -7.608, 3.170, 7.608]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.219, -6.657]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.686667}}
  start: [-1.585, -6.023, 2.257]
goal: {center: [1.585, 6.657], size: [0.380, 0.380], yaw: -0.321, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.340, 0.634, 0.4]}, pose: [0.000, -7.291]}
  - {shape: {box: [0.634, 1.268, 0.4]}, pose: [-2.853, -6.340]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [0.951, -6.657]}
  - {shape: {box: [1.268, 3.170, 0.4]}, pose: [2.536, -4.755]}
  - {shape: {box: [3.804, 0.634, 0.4]}, pose: [-1.268, -5.389]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [-0.951, -4.755]}
  - {shape: {box: [3.804, 0.634, 0.4]}, pose: [-1.268, -4.121]}
  - {shape: {box: [0.634, 3.170, 0.4]}, pose: [-2.853, -2.219]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [0.951, -2.853]}
  - {shape: {box: [5.072, 0.634, 0.4]}, pose: [0.634, -2.219]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [0.951, -1.585]}
  - {shape: {box: [1.268, 3.170, 0.4]}, pose: [2.536, 0.317]}
  - {shape: {box: [3.804, 0.634, 0.4]}, pose: [-1.268, -0.317]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [-0.951, 0.317]}
  - {shape: {box: [3.804, 0.634, 0.4]}, pose: [-1.268, 0.951]}
  - {shape: {box: [0.634, 3.170, 0.4]}, pose: [-2.853, 2.853]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [0.951, 2.219]}
  - {shape: {box: [5.072, 0.634, 0.4]}, pose: [0.634, 2.853]}
  - {shape: {box: [4.438, 0.634, 0.4]}, pose: [0.951, 3.487]}
  - {shape: {box: [1.268, 1.902, 0.4]}, pose: [2.536, 4.755]}
  - {shape: {box: [3.804, 0.634, 0.4]}, pose: [-1.268, 4.755]}
  - {shape: {box: [4.438, 1.902, 0.4]}, pose: [-0.951, 6.023]}
  - {shape: {box: [0.634, 1.268, 0.4]}, pose: [2.853, 6.340]}
  - {shape: {box: [6.340, 0.634, 0.4]}, pose: [0.000, 7.291]}
