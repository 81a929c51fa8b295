# yawed-serpentine_test3_012: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.643 rad is 2.788 rad from the start yaw 1.145 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000017: agent_radius=0.120 corridor=1.28 cell=0.307 shape=ell object=0.212x0.212 corners=13 run=5 yaw=1.145 goal_yaw=-1.643 yaw_tolerance=0.200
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
name: yawed-serpentine_test3_012_2dof
bounds: [-1.842, -4.912, 1.842, 4.912]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.381, -4.144]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.353333}}
  start: [-1.075, -4.144, 1.145]
goal: {center: [1.075, 4.452], size: [0.184, 0.184], yaw: -1.643, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.684, 0.307, 0.4]}, pose: [0.000, -4.758]}
  - {shape: {box: [0.307, 0.614, 0.4]}, pose: [-1.689, -4.298]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, -4.452]}
  - {shape: {box: [0.614, 1.535, 0.4]}, pose: [1.535, -3.530]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, -3.837]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [-0.461, -3.530]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, -3.224]}
  - {shape: {box: [0.307, 1.535, 0.4]}, pose: [-1.689, -2.302]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, -2.610]}
  - {shape: {box: [3.070, 0.307, 0.4]}, pose: [0.307, -2.302]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, -1.995]}
  - {shape: {box: [0.614, 1.535, 0.4]}, pose: [1.535, -1.075]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, -1.381]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [-0.461, -1.075]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, -0.768]}
  - {shape: {box: [0.307, 1.535, 0.4]}, pose: [-1.689, 0.154]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, -0.154]}
  - {shape: {box: [3.070, 0.307, 0.4]}, pose: [0.307, 0.154]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, 0.460]}
  - {shape: {box: [0.614, 1.535, 0.4]}, pose: [1.535, 1.381]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, 1.074]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [-0.461, 1.381]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, 1.689]}
  - {shape: {box: [0.307, 1.535, 0.4]}, pose: [-1.689, 2.609]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, 2.303]}
  - {shape: {box: [3.070, 0.307, 0.4]}, pose: [0.307, 2.609]}
  - {shape: {box: [2.763, 0.307, 0.4]}, pose: [0.460, 2.917]}
  - {shape: {box: [0.614, 0.921, 0.4]}, pose: [1.535, 3.530]}
  - {shape: {box: [2.456, 0.307, 0.4]}, pose: [-0.614, 3.530]}
  - {shape: {box: [2.763, 0.921, 0.4]}, pose: [-0.461, 4.144]}
  - {shape: {box: [0.307, 0.614, 0.4]}, pose: [1.688, 4.298]}
  - {shape: {box: [3.684, 0.307, 0.4]}, pose: [0.000, 4.759]}
