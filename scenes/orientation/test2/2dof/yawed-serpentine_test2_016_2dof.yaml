# yawed-serpentine_test2_016: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.768 rad is 0.645 rad from the start yaw 1.413 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000028: agent_radius=0.220 corridor=1.26 cell=0.554 shape=box object=0.355x0.355 corners=7 run=6 yaw=1.413 goal_yaw=0.768 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   #..##########
#   #..##########
#   ##.##########
#   ##..#########
#   ##..........#
#   ##########..#
#   ###########.#
#   ##########..#
#   ##..........#
#   ##..#########
#   ##.##########
#   ##..#########
#   ##..........#
#   ##########..#
#   ###########.#
#   ##########..#
#   ##..........#
#   ##..#########
#   #############
name: yawed-serpentine_test2_016_2dof
bounds: [-3.601, -5.540, 3.601, 5.540]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.216, -4.155]
object:
  shape: {box: [0.355, 0.355, 0.200]}
  start: [-1.662, -4.155, 1.413]
goal: {center: [-2.216, 4.709], size: [0.332, 0.332], yaw: 0.768, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.202, 0.554, 0.4]}, pose: [0.000, -5.263]}
  - {shape: {box: [1.108, 1.108, 0.4]}, pose: [-3.047, -4.432]}
  - {shape: {box: [4.986, 0.554, 0.4]}, pose: [1.108, -4.709]}
  - {shape: {box: [0.554, 2.770, 0.4]}, pose: [3.324, -3.047]}
  - {shape: {box: [5.540, 0.554, 0.4]}, pose: [-0.831, -3.601]}
  - {shape: {box: [6.094, 0.554, 0.4]}, pose: [-0.554, -3.047]}
  - {shape: {box: [5.540, 0.554, 0.4]}, pose: [-0.831, -2.493]}
  - {shape: {box: [1.108, 2.770, 0.4]}, pose: [-3.047, -0.831]}
  - {shape: {box: [4.986, 0.554, 0.4]}, pose: [1.108, -1.385]}
  - {shape: {box: [5.540, 0.554, 0.4]}, pose: [0.831, -0.831]}
  - {shape: {box: [4.986, 0.554, 0.4]}, pose: [1.108, -0.277]}
  - {shape: {box: [0.554, 2.770, 0.4]}, pose: [3.324, 1.385]}
  - {shape: {box: [5.540, 0.554, 0.4]}, pose: [-0.831, 0.831]}
  - {shape: {box: [6.094, 0.554, 0.4]}, pose: [-0.554, 1.385]}
  - {shape: {box: [5.540, 0.554, 0.4]}, pose: [-0.831, 1.939]}
  - {shape: {box: [1.108, 1.662, 0.4]}, pose: [-3.047, 3.047]}
  - {shape: {box: [4.986, 0.554, 0.4]}, pose: [1.108, 3.047]}
  - {shape: {box: [5.540, 1.662, 0.4]}, pose: [0.831, 4.155]}
  - {shape: {box: [0.554, 1.108, 0.4]}, pose: [-3.324, 4.432]}
  - {shape: {box: [7.202, 0.554, 0.4]}, pose: [0.000, 5.263]}
