# yawed-serpentine_test3_029: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.257 rad is 1.177 rad from the start yaw -2.434 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000038: agent_radius=0.120 corridor=1.46 cell=0.350 shape=cylinder object=0.182x0.182 corners=11 run=4 yaw=-2.434 goal_yaw=-1.257 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #..########
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ###########
name: yawed-serpentine_test3_029_2dof
bounds: [-1.925, -4.900, 1.925, 4.900]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.050, -4.375]
object:
  shape: {cylinder: [0.091, 0.200]}
  start: [-0.700, -4.025, -2.434]
goal: {center: [-1.050, 4.375], size: [0.210, 0.210], yaw: -1.257, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.850, 0.350, 0.4]}, pose: [0.000, -4.725]}
  - {shape: {box: [0.700, 0.700, 0.4]}, pose: [-1.575, -4.200]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, -4.375]}
  - {shape: {box: [0.350, 1.750, 0.4]}, pose: [1.750, -3.325]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, -3.675]}
  - {shape: {box: [3.150, 0.350, 0.4]}, pose: [-0.350, -3.325]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, -2.975]}
  - {shape: {box: [0.700, 1.750, 0.4]}, pose: [-1.575, -1.925]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, -2.275]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [0.525, -1.925]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, -1.575]}
  - {shape: {box: [0.350, 1.750, 0.4]}, pose: [1.750, -0.525]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, -0.875]}
  - {shape: {box: [3.150, 0.350, 0.4]}, pose: [-0.350, -0.525]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, -0.175]}
  - {shape: {box: [0.700, 1.750, 0.4]}, pose: [-1.575, 0.875]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, 0.525]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [0.525, 0.875]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, 1.225]}
  - {shape: {box: [0.350, 1.750, 0.4]}, pose: [1.750, 2.275]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, 1.925]}
  - {shape: {box: [3.150, 0.350, 0.4]}, pose: [-0.350, 2.275]}
  - {shape: {box: [2.800, 0.350, 0.4]}, pose: [-0.525, 2.625]}
  - {shape: {box: [0.700, 1.050, 0.4]}, pose: [-1.575, 3.325]}
  - {shape: {box: [2.450, 0.350, 0.4]}, pose: [0.700, 3.325]}
  - {shape: {box: [2.800, 1.050, 0.4]}, pose: [0.525, 4.025]}
  - {shape: {box: [0.350, 0.700, 0.4]}, pose: [-1.750, 4.200]}
  - {shape: {box: [3.850, 0.350, 0.4]}, pose: [0.000, 4.725]}
