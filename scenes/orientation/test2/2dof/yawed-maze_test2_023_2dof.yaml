# yawed-maze_test2_023: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.728 rad is 3.075 rad from the start yaw 0.347 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000046: agent_radius=0.170 corridor=1.25 cell=0.425 shape=stick aspect=2 object=0.289x0.145 size=18 yaw=0.347 goal_yaw=-2.728 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ##################
#   ##################
#   #..##########..###
#   #..............###
#   #.################
#   #..#..#..####..###
#   #.....#........###
#   ####.##.##########
#   #..#..#..####..###
#   #.....#........###
#   #.###########.####
#   #.##..####..#.####
#   #.##........#.####
#   #.##.#####.##.####
#   #..#..#..#..#..###
#   #.....#........###
#   ##################
name: yawed-maze_test2_023_2dof
bounds: [-3.825, -3.825, 3.825, 3.825]
robot: robots/disc_agent_r170.urdf
agent_start: [1.913, -0.212]
object:
  shape: {box: [0.289, 0.145, 0.200]}
  start: [-1.912, -1.912, 0.347]
goal: {center: [0.637, 1.913], size: [0.255, 0.255], yaw: -2.728, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.650, 0.425, 0.4]}, pose: [0.000, -3.612]}
  - {shape: {box: [0.425, 3.400, 0.4]}, pose: [-3.612, -1.700]}
  - {shape: {box: [0.425, 0.850, 0.4]}, pose: [-1.062, -2.975]}
  - {shape: {box: [1.275, 0.850, 0.4]}, pose: [3.188, -2.975]}
  - {shape: {box: [0.425, 0.425, 0.4]}, pose: [-2.337, -2.762]}
  - {shape: {box: [0.425, 0.425, 0.4]}, pose: [0.212, -2.762]}
  - {shape: {box: [0.425, 0.425, 0.4]}, pose: [1.488, -2.762]}
  - {shape: {box: [0.850, 1.275, 0.4]}, pose: [-2.550, -1.912]}
  - {shape: {box: [2.125, 0.425, 0.4]}, pose: [-0.637, -2.337]}
  - {shape: {box: [0.850, 0.425, 0.4]}, pose: [1.275, -2.337]}
  - {shape: {box: [1.700, 1.700, 0.4]}, pose: [2.975, -1.700]}
  - {shape: {box: [0.425, 0.850, 0.4]}, pose: [1.488, -1.700]}
  - {shape: {box: [1.700, 0.425, 0.4]}, pose: [-0.425, -1.487]}
  - {shape: {box: [4.675, 0.425, 0.4]}, pose: [-0.637, -1.062]}
  - {shape: {box: [0.425, 0.850, 0.4]}, pose: [-1.062, -0.425]}
  - {shape: {box: [1.275, 0.850, 0.4]}, pose: [3.188, -0.425]}
  - {shape: {box: [0.425, 0.425, 0.4]}, pose: [-2.337, -0.212]}
  - {shape: {box: [1.700, 0.425, 0.4]}, pose: [0.850, -0.212]}
  - {shape: {box: [1.700, 0.425, 0.4]}, pose: [-2.975, 0.212]}
  - {shape: {box: [0.850, 0.425, 0.4]}, pose: [-1.275, 0.212]}
  - {shape: {box: [4.250, 0.425, 0.4]}, pose: [1.700, 0.212]}
  - {shape: {box: [0.425, 2.125, 0.4]}, pose: [-3.612, 1.488]}
  - {shape: {box: [0.425, 0.850, 0.4]}, pose: [-1.062, 0.850]}
  - {shape: {box: [1.275, 0.850, 0.4]}, pose: [3.188, 0.850]}
  - {shape: {box: [0.425, 0.425, 0.4]}, pose: [-2.337, 1.063]}
  - {shape: {box: [1.700, 0.425, 0.4]}, pose: [0.850, 1.063]}
  - {shape: {box: [6.800, 0.425, 0.4]}, pose: [0.425, 1.488]}
  - {shape: {box: [1.275, 0.850, 0.4]}, pose: [3.188, 2.125]}
  - {shape: {box: [4.250, 0.425, 0.4]}, pose: [-0.425, 2.337]}
  - {shape: {box: [7.650, 1.275, 0.4]}, pose: [0.000, 3.188]}
