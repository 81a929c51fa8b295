# yawed-serpentine_test_012: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.199 rad is 1.420 rad from the start yaw 1.619 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000015: agent_radius=0.130 corridor=1.23 cell=0.320 shape=cylinder object=0.144x0.144 corners=11 run=6 yaw=1.619 goal_yaw=0.199 yaw_tolerance=0.200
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
#   ##.##########
#   ##..#########
#   ##..........#
#   ##########..#
#   ###########.#
#   ##########..#
#   ##..........#
#   ##..#########
#   #############
name: yawed-serpentine_test_012_2dof
bounds: [-2.080, -4.480, 2.080, 4.480]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.960, -4.000]
object:
  shape: {cylinder: [0.072, 0.200]}
  start: [-0.960, -3.680, 1.619]
goal: {center: [-1.280, 4.000], size: [0.192, 0.192], yaw: 0.199, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [0.000, -4.320]}
  - {shape: {box: [0.640, 0.640, 0.4]}, pose: [-1.760, -3.840]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, -4.000]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [1.920, -3.040]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, -3.360]}
  - {shape: {box: [3.520, 0.320, 0.4]}, pose: [-0.320, -3.040]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, -2.720]}
  - {shape: {box: [0.640, 1.600, 0.4]}, pose: [-1.760, -1.760]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, -2.080]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [0.480, -1.760]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, -1.440]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [1.920, -0.480]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, -0.800]}
  - {shape: {box: [3.520, 0.320, 0.4]}, pose: [-0.320, -0.480]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, -0.160]}
  - {shape: {box: [0.640, 1.600, 0.4]}, pose: [-1.760, 0.800]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, 0.480]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [0.480, 0.800]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, 1.120]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [1.920, 2.080]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, 1.760]}
  - {shape: {box: [3.520, 0.320, 0.4]}, pose: [-0.320, 2.080]}
  - {shape: {box: [3.200, 0.320, 0.4]}, pose: [-0.480, 2.400]}
  - {shape: {box: [0.640, 0.960, 0.4]}, pose: [-1.760, 3.040]}
  - {shape: {box: [2.880, 0.320, 0.4]}, pose: [0.640, 3.040]}
  - {shape: {box: [3.200, 0.960, 0.4]}, pose: [0.480, 3.680]}
  - {shape: {box: [0.320, 0.640, 0.4]}, pose: [-1.920, 3.840]}
  - {shape: {box: [4.160, 0.320, 0.4]}, pose: [0.000, 4.320]}
