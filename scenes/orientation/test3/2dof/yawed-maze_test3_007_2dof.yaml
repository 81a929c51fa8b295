# yawed-maze_test3_007: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.552 rad is 2.978 rad from the start yaw 0.753 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000010: agent_radius=0.210 corridor=1.47 cell=0.617 shape=ell object=0.376x0.376 size=16 yaw=0.753 goal_yaw=-2.552 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #..####..#..#..#
#   #........#.....#
#   #.#####.##.##.##
#   #.##..#..#.##..#
#   #.##.....#.##..#
#   #.##.#####.#####
#   #.##.##..#..#..#
#   #.##.##........#
#   #.##.##.#####.##
#   #.##..#..#..#..#
#   #.##..#..#.....#
#   #.########.##.##
#   #..#######..#..#
#   #...........#..#
#   ################
name: yawed-maze_test3_007_2dof
bounds: [-4.936, -4.936, 4.936, 4.936]
robot: robots/disc_agent_r210.urdf
agent_start: [1.543, -0.309]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.626667}}
  start: [-0.309, 1.543, 0.753]
goal: {center: [-2.159, -0.309], size: [0.370, 0.370], yaw: -2.552, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.872, 0.617, 0.4]}, pose: [0.000, -4.627]}
  - {shape: {box: [0.617, 8.638, 0.4]}, pose: [-4.627, 0.000]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [2.777, -3.702]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [4.627, -3.702]}
  - {shape: {box: [4.319, 0.617, 0.4]}, pose: [-0.925, -3.393]}
  - {shape: {box: [4.936, 0.617, 0.4]}, pose: [-1.234, -2.776]}
  - {shape: {box: [1.234, 0.617, 0.4]}, pose: [2.468, -2.776]}
  - {shape: {box: [1.234, 0.617, 0.4]}, pose: [4.319, -2.776]}
  - {shape: {box: [1.234, 4.936, 0.4]}, pose: [-3.085, 0.000]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [-0.925, -1.851]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [0.925, -1.851]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [4.627, -1.851]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [2.777, -1.542]}
  - {shape: {box: [1.234, 1.851, 0.4]}, pose: [-1.234, -0.309]}
  - {shape: {box: [3.085, 0.617, 0.4]}, pose: [1.543, -0.925]}
  - {shape: {box: [1.234, 0.617, 0.4]}, pose: [4.319, -0.925]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [4.627, 0.000]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [0.925, 0.309]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [2.777, 0.309]}
  - {shape: {box: [3.085, 0.617, 0.4]}, pose: [-0.309, 0.925]}
  - {shape: {box: [3.085, 0.617, 0.4]}, pose: [3.393, 0.925]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [0.925, 1.851]}
  - {shape: {box: [1.234, 1.851, 0.4]}, pose: [2.468, 2.159]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [4.627, 1.851]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [-0.925, 2.159]}
  - {shape: {box: [3.085, 0.617, 0.4]}, pose: [-2.159, 2.777]}
  - {shape: {box: [1.234, 0.617, 0.4]}, pose: [0.617, 2.777]}
  - {shape: {box: [1.234, 0.617, 0.4]}, pose: [4.319, 2.777]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [0.925, 3.702]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [4.627, 3.702]}
  - {shape: {box: [2.468, 0.617, 0.4]}, pose: [-1.851, 4.011]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [2.777, 4.011]}
  - {shape: {box: [9.872, 0.617, 0.4]}, pose: [0.000, 4.627]}
