# yawed-serpentine_dev_010: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.508 rad is 0.314 rad from the start yaw 2.822 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 16: agent_radius=0.160 corridor=1.48 cell=0.474 shape=ell object=0.209x0.209 corners=5 run=6 yaw=2.822 goal_yaw=2.508 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   ##########..#
#   ##########..#
#   ##########.##
#   #########..##
#   #..........##
#   #..##########
#   #.###########
#   #..##########
#   #..........##
#   #########..##
#   ##########.##
#   #########..##
#   #..........##
#   #..##########
#   #############
name: yawed-serpentine_dev_010_2dof
bounds: [-3.081, -3.792, 3.081, 3.792]
robot: robots/disc_agent_r160.urdf
agent_start: [-2.370, -3.081]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.348333}}
  start: [-1.896, -2.607, 2.822]
goal: {center: [1.896, 3.081], size: [0.284, 0.284], yaw: 2.508, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.162, 0.474, 0.4]}, pose: [0.000, -3.555]}
  - {shape: {box: [0.474, 0.948, 0.4]}, pose: [-2.844, -2.844]}
  - {shape: {box: [4.740, 0.474, 0.4]}, pose: [0.711, -3.081]}
  - {shape: {box: [0.948, 2.370, 0.4]}, pose: [2.607, -1.659]}
  - {shape: {box: [4.266, 0.474, 0.4]}, pose: [-0.948, -2.133]}
  - {shape: {box: [4.740, 0.474, 0.4]}, pose: [-0.711, -1.659]}
  - {shape: {box: [4.266, 0.474, 0.4]}, pose: [-0.948, -1.185]}
  - {shape: {box: [0.474, 2.370, 0.4]}, pose: [-2.844, 0.237]}
  - {shape: {box: [4.740, 0.474, 0.4]}, pose: [0.711, -0.237]}
  - {shape: {box: [5.214, 0.474, 0.4]}, pose: [0.474, 0.237]}
  - {shape: {box: [4.740, 0.474, 0.4]}, pose: [0.711, 0.711]}
  - {shape: {box: [0.948, 1.422, 0.4]}, pose: [2.607, 1.659]}
  - {shape: {box: [4.266, 0.474, 0.4]}, pose: [-0.948, 1.659]}
  - {shape: {box: [4.740, 1.422, 0.4]}, pose: [-0.711, 2.607]}
  - {shape: {box: [0.474, 0.948, 0.4]}, pose: [2.844, 2.844]}
  - {shape: {box: [6.162, 0.474, 0.4]}, pose: [0.000, 3.555]}
