# yawed-serpentine_test2_028: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 123 yaw step(s) of 2.5 deg (grid 0.020 m, 2593831 nodes expanded)
# needs a turn: the goal yaw 0.293 rad is 1.689 rad from the start yaw -1.396 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000047: agent_radius=0.240 corridor=1.33 cell=0.638 shape=ell object=0.325x0.325 corners=13 run=5 yaw=-1.396 goal_yaw=0.293 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #########..#
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   ############
name: yawed-serpentine_test2_028
bounds: [-3.828, -10.208, 3.828, 10.208]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-2.871, -9.251]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.541667}}
  start: [-2.233, -8.613, -1.396]
goal: {center: [2.233, 9.251], size: [0.383, 0.383], yaw: 0.293, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.656, 0.638, 0.4]}, pose: [0.000, -9.889]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-3.509, -8.932]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, -9.251]}
  - {shape: {box: [1.276, 3.190, 0.4]}, pose: [3.190, -7.337]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, -7.975]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [-0.957, -7.337]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, -6.699]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-3.509, -4.785]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, -5.423]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [0.638, -4.785]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, -4.147]}
  - {shape: {box: [1.276, 3.190, 0.4]}, pose: [3.190, -2.233]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, -2.871]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [-0.957, -2.233]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, -1.595]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-3.509, 0.319]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, -0.319]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [0.638, 0.319]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, 0.957]}
  - {shape: {box: [1.276, 3.190, 0.4]}, pose: [3.190, 2.871]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, 2.233]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [-0.957, 2.871]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, 3.509]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-3.509, 5.423]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, 4.785]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [0.638, 5.423]}
  - {shape: {box: [5.742, 0.638, 0.4]}, pose: [0.957, 6.061]}
  - {shape: {box: [1.276, 1.914, 0.4]}, pose: [3.190, 7.337]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [-1.276, 7.337]}
  - {shape: {box: [5.742, 1.914, 0.4]}, pose: [-0.957, 8.613]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [3.509, 8.932]}
  - {shape: {box: [7.656, 0.638, 0.4]}, pose: [0.000, 9.889]}
