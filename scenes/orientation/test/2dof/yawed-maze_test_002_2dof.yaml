# yawed-maze_test_002: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.004 rad is 1.857 rad from the start yaw 2.861 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000003: agent_radius=0.150 corridor=1.49 cell=0.447 shape=ell object=0.286x0.286 size=16 yaw=2.861 goal_yaw=1.004 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #..#..#..####..#
#   #.....#........#
#   #.##.##.#####.##
#   #.##..#..#..#..#
#   #.##.....#.....#
#   #.########.#####
#   #..#..#..#.##..#
#   #.....#..#.##..#
#   ####.##.##.##.##
#   #..#.##..#..#.##
#   #..#.##.....#.##
#   #.##.##.#####.##
#   #..#..#..####..#
#   #.....#........#
#   ################
name: yawed-maze_test_002_2dof
bounds: [-3.576, -3.576, 3.576, 3.576]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.905, 2.459]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.476667}}
  start: [-1.565, 2.459, 2.861]
goal: {center: [2.459, -2.905], size: [0.268, 0.268], yaw: 1.004, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.152, 0.447, 0.4]}, pose: [0.000, -3.353]}
  - {shape: {box: [0.447, 2.235, 0.4]}, pose: [-3.353, -2.011]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [-0.671, -2.682]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [3.353, -2.682]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [-2.011, -2.458]}
  - {shape: {box: [1.788, 0.447, 0.4]}, pose: [1.341, -2.458]}
  - {shape: {box: [0.894, 0.447, 0.4]}, pose: [-2.235, -2.011]}
  - {shape: {box: [0.894, 1.788, 0.4]}, pose: [-0.894, -1.341]}
  - {shape: {box: [2.235, 0.447, 0.4]}, pose: [1.118, -2.011]}
  - {shape: {box: [0.894, 1.788, 0.4]}, pose: [3.129, -1.341]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [-2.011, -1.341]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [2.012, -1.341]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [0.671, -1.118]}
  - {shape: {box: [1.788, 0.447, 0.4]}, pose: [-2.682, -0.671]}
  - {shape: {box: [0.894, 0.447, 0.4]}, pose: [0.447, -0.671]}
  - {shape: {box: [0.894, 1.341, 0.4]}, pose: [1.788, -0.224]}
  - {shape: {box: [0.447, 3.576, 0.4]}, pose: [-3.353, 1.341]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [-0.671, 0.000]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [0.671, 0.000]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [3.353, 0.000]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [-2.011, 0.224]}
  - {shape: {box: [3.576, 0.447, 0.4]}, pose: [-0.894, 0.671]}
  - {shape: {box: [2.235, 0.447, 0.4]}, pose: [2.459, 0.671]}
  - {shape: {box: [0.894, 1.341, 0.4]}, pose: [-2.235, 1.565]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [0.671, 1.341]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [3.353, 1.341]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [-0.671, 1.565]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [2.012, 1.565]}
  - {shape: {box: [0.894, 0.447, 0.4]}, pose: [-0.894, 2.012]}
  - {shape: {box: [2.235, 0.447, 0.4]}, pose: [1.118, 2.012]}
  - {shape: {box: [0.894, 0.447, 0.4]}, pose: [3.129, 2.012]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [-0.671, 2.682]}
  - {shape: {box: [0.447, 0.894, 0.4]}, pose: [3.353, 2.682]}
  - {shape: {box: [0.447, 0.447, 0.4]}, pose: [-2.011, 2.906]}
  - {shape: {box: [1.788, 0.447, 0.4]}, pose: [1.341, 2.906]}
  - {shape: {box: [7.152, 0.447, 0.4]}, pose: [0.000, 3.353]}
