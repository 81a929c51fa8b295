# yawed-maze_test3_005: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.740 rad is 0.358 rad from the start yaw -0.382 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000007: agent_radius=0.210 corridor=1.34 cell=0.563 shape=stick aspect=3 object=0.259x0.086 size=12 yaw=-0.382 goal_yaw=-0.740 yaw_tolerance=0.200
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
#   #.....#..###
#   ############
name: yawed-maze_test3_005_2dof
bounds: [-3.378, -3.378, 3.378, 3.378]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.970, -1.970]
object:
  shape: {box: [0.259, 0.086, 0.200]}
  start: [-2.533, 0.844, -0.382]
goal: {center: [0.844, -2.533], size: [0.338, 0.338], yaw: -0.740, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.756, 0.563, 0.4]}, pose: [0.000, -3.096]}
  - {shape: {box: [0.563, 4.504, 0.4]}, pose: [-3.096, -0.563]}
  - {shape: {box: [0.563, 1.126, 0.4]}, pose: [0.281, -2.252]}
  - {shape: {box: [1.689, 1.126, 0.4]}, pose: [2.533, -2.252]}
  - {shape: {box: [0.563, 0.563, 0.4]}, pose: [-1.407, -1.970]}
  - {shape: {box: [2.815, 0.563, 0.4]}, pose: [-0.845, -1.407]}
  - {shape: {box: [2.252, 2.252, 0.4]}, pose: [2.252, -0.563]}
  - {shape: {box: [0.563, 1.126, 0.4]}, pose: [0.281, -0.563]}
  - {shape: {box: [0.563, 0.563, 0.4]}, pose: [-1.407, -0.281]}
  - {shape: {box: [1.126, 0.563, 0.4]}, pose: [-1.689, 0.281]}
  - {shape: {box: [1.126, 0.563, 0.4]}, pose: [0.000, 0.281]}
  - {shape: {box: [0.563, 1.126, 0.4]}, pose: [-1.407, 1.126]}
  - {shape: {box: [1.689, 1.126, 0.4]}, pose: [2.533, 1.126]}
  - {shape: {box: [0.563, 0.563, 0.4]}, pose: [0.281, 1.408]}
  - {shape: {box: [6.756, 1.689, 0.4]}, pose: [0.000, 2.533]}
