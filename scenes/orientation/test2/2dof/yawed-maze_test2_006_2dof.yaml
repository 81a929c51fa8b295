# yawed-maze_test2_006: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.745 rad is 2.231 rad from the start yaw 1.486 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000011: agent_radius=0.250 corridor=1.49 cell=0.745 shape=box object=0.522x0.522 size=12 yaw=1.486 goal_yaw=-0.745 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #.#####.####
#   #.##..#..###
#   #.##.....###
#   #.##.##.####
#   #..#..#..###
#   #..#..#..###
#   ############
name: yawed-maze_test2_006_2dof
bounds: [-4.470, -4.470, 4.470, 4.470]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.117, -2.607]
object:
  shape: {box: [0.522, 0.522, 0.200]}
  start: [-1.117, -1.117, 1.486]
goal: {center: [-3.353, -3.353], size: [0.447, 0.447], yaw: -0.745, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.940, 0.745, 0.4]}, pose: [0.000, -4.098]}
  - {shape: {box: [0.745, 5.960, 0.4]}, pose: [-4.098, -0.745]}
  - {shape: {box: [0.745, 1.490, 0.4]}, pose: [-1.862, -2.980]}
  - {shape: {box: [0.745, 1.490, 0.4]}, pose: [0.373, -2.980]}
  - {shape: {box: [2.235, 1.490, 0.4]}, pose: [3.353, -2.980]}
  - {shape: {box: [1.490, 2.235, 0.4]}, pose: [-2.235, -1.117]}
  - {shape: {box: [1.490, 0.745, 0.4]}, pose: [0.000, -1.862]}
  - {shape: {box: [2.980, 0.745, 0.4]}, pose: [2.980, -1.862]}
  - {shape: {box: [2.235, 1.490, 0.4]}, pose: [3.353, -0.745]}
  - {shape: {box: [0.745, 0.745, 0.4]}, pose: [0.373, -0.372]}
  - {shape: {box: [3.725, 0.745, 0.4]}, pose: [-1.117, 0.373]}
  - {shape: {box: [2.980, 0.745, 0.4]}, pose: [2.980, 0.373]}
  - {shape: {box: [2.235, 1.490, 0.4]}, pose: [3.353, 1.490]}
  - {shape: {box: [2.980, 0.745, 0.4]}, pose: [-0.745, 1.862]}
  - {shape: {box: [8.940, 2.235, 0.4]}, pose: [0.000, 3.353]}
