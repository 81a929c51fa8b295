# yawed-serpentine_test_001: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.753 rad is 0.992 rad from the start yaw 1.745 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000002: agent_radius=0.190 corridor=1.21 cell=0.460 shape=ell object=0.299x0.299 corners=16 run=4 yaw=1.745 goal_yaw=0.753 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   ##########
name: yawed-serpentine_test_001_2dof
bounds: [-2.300, -8.510, 2.300, 8.510]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.610, -7.820]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.498333}}
  start: [-1.150, -7.360, 1.745]
goal: {center: [1.610, 7.360], size: [0.276, 0.276], yaw: 0.753, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.600, 0.460, 0.4]}, pose: [0.000, -8.280]}
  - {shape: {box: [0.460, 0.920, 0.4]}, pose: [-2.070, -7.590]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, -7.820]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [2.070, -6.440]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, -6.900]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [-0.460, -6.440]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, -5.980]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [-2.070, -4.600]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, -5.060]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [0.460, -4.600]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, -4.140]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [2.070, -2.760]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, -3.220]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [-0.460, -2.760]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, -2.300]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [-2.070, -0.920]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, -1.380]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [0.460, -0.920]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, -0.460]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [2.070, 0.920]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, 0.460]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [-0.460, 0.920]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, 1.380]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [-2.070, 2.760]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, 2.300]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [0.460, 2.760]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, 3.220]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [2.070, 4.600]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, 4.140]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [-0.460, 4.600]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, 5.060]}
  - {shape: {box: [0.460, 2.300, 0.4]}, pose: [-2.070, 6.440]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, 5.980]}
  - {shape: {box: [3.680, 0.460, 0.4]}, pose: [0.460, 6.440]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [0.690, 6.900]}
  - {shape: {box: [0.460, 0.920, 0.4]}, pose: [2.070, 7.590]}
  - {shape: {box: [3.220, 0.460, 0.4]}, pose: [-0.690, 7.820]}
  - {shape: {box: [4.600, 0.460, 0.4]}, pose: [0.000, 8.280]}
