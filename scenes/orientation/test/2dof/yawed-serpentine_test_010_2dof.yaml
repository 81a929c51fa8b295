# yawed-serpentine_test_010: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.776 rad is 2.015 rad from the start yaw -0.761 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000012: agent_radius=0.150 corridor=1.39 cell=0.417 shape=ell object=0.267x0.267 corners=8 run=6 yaw=-0.761 goal_yaw=-2.776 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: yawed-serpentine_test_010_2dof
bounds: [-2.502, -4.378, 2.502, 4.378]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.876, -3.753]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.445}}
  start: [-1.459, -3.336, -0.761]
goal: {center: [1.877, 3.336], size: [0.250, 0.250], yaw: -2.776, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.004, 0.417, 0.4]}, pose: [0.000, -4.170]}
  - {shape: {box: [0.417, 0.834, 0.4]}, pose: [-2.293, -3.544]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [0.626, -3.753]}
  - {shape: {box: [0.417, 2.085, 0.4]}, pose: [2.293, -2.502]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [-0.625, -2.919]}
  - {shape: {box: [4.170, 0.417, 0.4]}, pose: [-0.417, -2.502]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [-0.625, -2.085]}
  - {shape: {box: [0.417, 2.085, 0.4]}, pose: [-2.293, -0.834]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [0.626, -1.251]}
  - {shape: {box: [4.170, 0.417, 0.4]}, pose: [0.417, -0.834]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [0.626, -0.417]}
  - {shape: {box: [0.417, 2.085, 0.4]}, pose: [2.293, 0.834]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [-0.625, 0.417]}
  - {shape: {box: [4.170, 0.417, 0.4]}, pose: [-0.417, 0.834]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [-0.625, 1.251]}
  - {shape: {box: [0.417, 2.085, 0.4]}, pose: [-2.293, 2.502]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [0.626, 2.085]}
  - {shape: {box: [4.170, 0.417, 0.4]}, pose: [0.417, 2.502]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [0.626, 2.919]}
  - {shape: {box: [0.417, 0.834, 0.4]}, pose: [2.293, 3.545]}
  - {shape: {box: [3.753, 0.417, 0.4]}, pose: [-0.625, 3.753]}
  - {shape: {box: [5.004, 0.417, 0.4]}, pose: [0.000, 4.170]}
