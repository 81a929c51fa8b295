# yawed-serpentine_test3_007: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.314 rad is 3.126 rad from the start yaw -0.843 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000011: agent_radius=0.190 corridor=1.24 cell=0.471 shape=box object=0.273x0.273 corners=6 run=3 yaw=-0.843 goal_yaw=2.314 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #########
name: yawed-serpentine_test3_007_2dof
bounds: [-2.119, -4.003, 2.119, 4.003]
robot: robots/disc_agent_r190.urdf
agent_start: [-0.942, -3.297]
object:
  shape: {box: [0.273, 0.273, 0.200]}
  start: [-0.942, -2.826, -0.843]
goal: {center: [-1.413, 2.826], size: [0.283, 0.283], yaw: 2.314, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.239, 0.471, 0.4]}, pose: [0.000, -3.768]}
  - {shape: {box: [0.471, 0.942, 0.4]}, pose: [-1.884, -3.061]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [0.706, -3.297]}
  - {shape: {box: [0.471, 2.355, 0.4]}, pose: [1.884, -1.884]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [-0.707, -2.355]}
  - {shape: {box: [3.297, 0.471, 0.4]}, pose: [-0.471, -1.884]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [-0.707, -1.413]}
  - {shape: {box: [0.471, 2.355, 0.4]}, pose: [-1.884, 0.000]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [0.706, -0.471]}
  - {shape: {box: [3.297, 0.471, 0.4]}, pose: [0.471, 0.000]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [0.706, 0.471]}
  - {shape: {box: [0.471, 2.355, 0.4]}, pose: [1.884, 1.884]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [-0.707, 1.413]}
  - {shape: {box: [3.297, 0.471, 0.4]}, pose: [-0.471, 1.884]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [-0.707, 2.355]}
  - {shape: {box: [0.471, 0.942, 0.4]}, pose: [-1.884, 3.061]}
  - {shape: {box: [2.826, 0.471, 0.4]}, pose: [0.706, 3.297]}
  - {shape: {box: [4.239, 0.471, 0.4]}, pose: [0.000, 3.768]}
