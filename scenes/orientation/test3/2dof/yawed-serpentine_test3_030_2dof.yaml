# yawed-serpentine_test3_030: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.905 rad is 1.914 rad from the start yaw -1.464 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000039: agent_radius=0.210 corridor=1.38 cell=0.580 shape=ell object=0.354x0.354 corners=10 run=9 yaw=-1.464 goal_yaw=2.905 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   ###############
name: yawed-serpentine_test3_030_2dof
bounds: [-4.350, -7.250, 4.350, 7.250]
robot: robots/disc_agent_r210.urdf
agent_start: [-2.900, -6.380]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.59}}
  start: [-2.900, -5.800, -1.464]
goal: {center: [-3.480, 5.800], size: [0.348, 0.348], yaw: 2.905, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.700, 0.580, 0.4]}, pose: [0.000, -6.960]}
  - {shape: {box: [0.580, 1.160, 0.4]}, pose: [-4.060, -6.090]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, -6.380]}
  - {shape: {box: [0.580, 2.900, 0.4]}, pose: [4.060, -4.640]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, -5.220]}
  - {shape: {box: [7.540, 0.580, 0.4]}, pose: [-0.580, -4.640]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, -4.060]}
  - {shape: {box: [0.580, 2.900, 0.4]}, pose: [-4.060, -2.320]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, -2.900]}
  - {shape: {box: [7.540, 0.580, 0.4]}, pose: [0.580, -2.320]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, -1.740]}
  - {shape: {box: [0.580, 2.900, 0.4]}, pose: [4.060, 0.000]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, -0.580]}
  - {shape: {box: [7.540, 0.580, 0.4]}, pose: [-0.580, 0.000]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, 0.580]}
  - {shape: {box: [0.580, 2.900, 0.4]}, pose: [-4.060, 2.320]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, 1.740]}
  - {shape: {box: [7.540, 0.580, 0.4]}, pose: [0.580, 2.320]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, 2.900]}
  - {shape: {box: [0.580, 2.900, 0.4]}, pose: [4.060, 4.640]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, 4.060]}
  - {shape: {box: [7.540, 0.580, 0.4]}, pose: [-0.580, 4.640]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [-0.870, 5.220]}
  - {shape: {box: [0.580, 1.160, 0.4]}, pose: [-4.060, 6.090]}
  - {shape: {box: [6.960, 0.580, 0.4]}, pose: [0.870, 6.380]}
  - {shape: {box: [8.700, 0.580, 0.4]}, pose: [0.000, 6.960]}
