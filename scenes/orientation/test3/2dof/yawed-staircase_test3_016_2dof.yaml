# yawed-staircase_test3_016: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.339 rad is 2.668 rad from the start yaw 2.329 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000024: agent_radius=0.240 corridor=1.15 cell=0.552 shape=stick aspect=5 object=0.057x0.287 corners=8 run=1 yaw=2.329 goal_yaw=-0.339 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######################
#   ####################..#
#   #################.....#
#   #################..####
#   #################.#####
#   ################..#####
#   #############.....#####
#   #############..########
#   #############.#########
#   ############..#########
#   #########.....#########
#   #########..############
#   #########.#############
#   ########..#############
#   #####.....#############
#   #####..################
#   #####.#################
#   ####..#################
#   #.....#################
#   #..####################
#   #######################
name: yawed-staircase_test3_016_2dof
bounds: [-6.348, -5.796, 6.348, 5.796]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.968, -4.968]
object:
  shape: {box: [0.057, 0.287, 0.200]}
  start: [-4.968, -4.416, 2.329]
goal: {center: [5.520, 4.416], size: [0.331, 0.331], yaw: -0.339, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [12.696, 0.552, 0.4]}, pose: [0.000, -5.520]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [-6.072, -4.692]}
  - {shape: {box: [11.040, 0.552, 0.4]}, pose: [0.828, -4.968]}
  - {shape: {box: [9.384, 1.656, 0.4]}, pose: [1.656, -3.864]}
  - {shape: {box: [2.208, 0.552, 0.4]}, pose: [-5.244, -3.864]}
  - {shape: {box: [2.760, 1.656, 0.4]}, pose: [-4.968, -2.760]}
  - {shape: {box: [8.832, 0.552, 0.4]}, pose: [1.932, -2.760]}
  - {shape: {box: [7.176, 1.656, 0.4]}, pose: [2.760, -1.656]}
  - {shape: {box: [4.416, 0.552, 0.4]}, pose: [-4.140, -1.656]}
  - {shape: {box: [4.968, 1.656, 0.4]}, pose: [-3.864, -0.552]}
  - {shape: {box: [6.624, 0.552, 0.4]}, pose: [3.036, -0.552]}
  - {shape: {box: [4.968, 1.656, 0.4]}, pose: [3.864, 0.552]}
  - {shape: {box: [6.624, 0.552, 0.4]}, pose: [-3.036, 0.552]}
  - {shape: {box: [7.176, 1.656, 0.4]}, pose: [-2.760, 1.656]}
  - {shape: {box: [4.416, 0.552, 0.4]}, pose: [4.140, 1.656]}
  - {shape: {box: [2.760, 1.656, 0.4]}, pose: [4.968, 2.760]}
  - {shape: {box: [8.832, 0.552, 0.4]}, pose: [-1.932, 2.760]}
  - {shape: {box: [9.384, 1.656, 0.4]}, pose: [-1.656, 3.864]}
  - {shape: {box: [2.208, 0.552, 0.4]}, pose: [5.244, 3.864]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [6.072, 4.692]}
  - {shape: {box: [11.040, 0.552, 0.4]}, pose: [-0.828, 4.968]}
  - {shape: {box: [12.696, 0.552, 0.4]}, pose: [0.000, 5.520]}
