# yawed-serpentine_dev_008: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 3.093 rad is 2.715 rad from the start yaw -0.475 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 14: agent_radius=0.230 corridor=1.49 cell=0.685 shape=ell object=0.281x0.281 corners=13 run=7 yaw=-0.475 goal_yaw=3.093 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ###########..#
#   ###########..#
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   #.############
#   #..###########
#   #...........##
#   ##########..##
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   #.############
#   #..###########
#   #...........##
#   ##########..##
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   #.############
#   #..###########
#   #...........##
#   ##########..##
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   ##############
name: yawed-serpentine_dev_008_2dof
bounds: [-4.795, -10.960, 4.795, 10.960]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.768, -9.248]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.468333}}
  start: [-3.082, -9.248, -0.475]
goal: {center: [3.083, 9.933], size: [0.411, 0.411], yaw: 3.093, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.590, 0.685, 0.4]}, pose: [0.000, -10.618]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-4.452, -9.590]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, -9.933]}
  - {shape: {box: [1.370, 3.425, 0.4]}, pose: [4.110, -7.878]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, -8.562]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [-1.027, -7.878]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, -7.193]}
  - {shape: {box: [0.685, 3.425, 0.4]}, pose: [-4.452, -5.138]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, -5.823]}
  - {shape: {box: [8.220, 0.685, 0.4]}, pose: [0.685, -5.138]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, -4.453]}
  - {shape: {box: [1.370, 3.425, 0.4]}, pose: [4.110, -2.398]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, -3.083]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [-1.027, -2.398]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, -1.713]}
  - {shape: {box: [0.685, 3.425, 0.4]}, pose: [-4.452, 0.342]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, -0.342]}
  - {shape: {box: [8.220, 0.685, 0.4]}, pose: [0.685, 0.342]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, 1.027]}
  - {shape: {box: [1.370, 3.425, 0.4]}, pose: [4.110, 3.082]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, 2.398]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [-1.027, 3.082]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, 3.768]}
  - {shape: {box: [0.685, 3.425, 0.4]}, pose: [-4.452, 5.823]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, 5.137]}
  - {shape: {box: [8.220, 0.685, 0.4]}, pose: [0.685, 5.823]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [1.028, 6.508]}
  - {shape: {box: [1.370, 2.055, 0.4]}, pose: [4.110, 7.878]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-1.370, 7.878]}
  - {shape: {box: [7.535, 2.055, 0.4]}, pose: [-1.027, 9.248]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [4.453, 9.590]}
  - {shape: {box: [9.590, 0.685, 0.4]}, pose: [0.000, 10.617]}
