# yawed-maze_test2_010: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.314 rad is 0.827 rad from the start yaw -1.141 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000022: agent_radius=0.180 corridor=1.36 cell=0.490 shape=stick aspect=5 object=0.052x0.260 size=12 yaw=-1.141 goal_yaw=-0.314 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #..#.....###
#   #.##.##.####
#   #..#..#.####
#   #.....#.####
#   #.#####.####
#   #..#..#..###
#   #..#.....###
#   ############
name: yawed-maze_test2_010_2dof
bounds: [-2.940, -2.940, 2.940, 2.940]
robot: robots/disc_agent_r180.urdf
agent_start: [0.735, -0.735]
object:
  shape: {box: [0.052, 0.260, 0.200]}
  start: [0.735, -2.205, -1.141]
goal: {center: [-2.205, -2.205], size: [0.294, 0.294], yaw: -0.314, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.880, 0.490, 0.4]}, pose: [0.000, -2.695]}
  - {shape: {box: [0.490, 3.920, 0.4]}, pose: [-2.695, -0.490]}
  - {shape: {box: [0.490, 0.980, 0.4]}, pose: [-1.225, -1.960]}
  - {shape: {box: [1.470, 0.980, 0.4]}, pose: [2.205, -1.960]}
  - {shape: {box: [0.490, 0.490, 0.4]}, pose: [0.245, -1.715]}
  - {shape: {box: [2.450, 0.490, 0.4]}, pose: [-0.735, -1.225]}
  - {shape: {box: [1.960, 1.960, 0.4]}, pose: [1.960, -0.490]}
  - {shape: {box: [0.490, 0.980, 0.4]}, pose: [0.245, -0.490]}
  - {shape: {box: [0.490, 0.490, 0.4]}, pose: [-1.225, -0.245]}
  - {shape: {box: [0.980, 0.490, 0.4]}, pose: [-1.470, 0.245]}
  - {shape: {box: [0.980, 0.490, 0.4]}, pose: [0.000, 0.245]}
  - {shape: {box: [0.490, 0.980, 0.4]}, pose: [-1.225, 0.980]}
  - {shape: {box: [1.470, 0.980, 0.4]}, pose: [2.205, 0.980]}
  - {shape: {box: [0.490, 0.490, 0.4]}, pose: [0.245, 1.225]}
  - {shape: {box: [5.880, 1.470, 0.4]}, pose: [0.000, 2.205]}
