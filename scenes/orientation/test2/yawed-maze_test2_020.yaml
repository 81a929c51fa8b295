# yawed-maze_test2_020: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 79 yaw step(s) of 2.5 deg (grid 0.020 m, 1651553 nodes expanded)
# needs a turn: no
# yawed-maze seed 2000040: agent_radius=0.250 corridor=1.37 cell=0.685 shape=ell object=0.390x0.390 size=17 yaw=1.189 goal_yaw=1.092 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   #################
#   #..#..#..#..#..##
#   #..#.....#.....##
#   #.##.##.##.######
#   #..#..#.##.##..##
#   #.....#.##.##..##
#   #.#####.##.##.###
#   #.##..#..#.##.###
#   #.##.....#.##.###
#   #.##.#####.##.###
#   #.##.##..#..#.###
#   #.##.##.....#.###
#   #.##.##.#####.###
#   #..#..#..####..##
#   #..#...........##
#   #################
name: yawed-maze_test2_020
bounds: [-5.823, -5.823, 5.823, 5.823]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [3.425, -4.795]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.65}}
  start: [-2.740, -2.740, 1.189]
goal: {center: [1.370, 1.370], size: [0.411, 0.411], yaw: 1.092, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [11.645, 0.685, 0.4]}, pose: [0.000, -5.480]}
  - {shape: {box: [0.685, 9.590, 0.4]}, pose: [-5.480, -0.343]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-3.425, -4.453]}
  - {shape: {box: [1.370, 1.370, 0.4]}, pose: [5.138, -4.453]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [-1.370, -4.110]}
  - {shape: {box: [2.740, 0.685, 0.4]}, pose: [1.712, -4.110]}
  - {shape: {box: [1.370, 4.110, 0.4]}, pose: [-3.768, -1.713]}
  - {shape: {box: [1.370, 2.055, 0.4]}, pose: [-1.713, -2.740]}
  - {shape: {box: [3.425, 0.685, 0.4]}, pose: [1.370, -3.425]}
  - {shape: {box: [2.055, 4.795, 0.4]}, pose: [4.795, -1.370]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [2.740, -2.398]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [0.685, -2.055]}
  - {shape: {box: [3.425, 0.685, 0.4]}, pose: [-0.685, -1.370]}
  - {shape: {box: [1.370, 4.110, 0.4]}, pose: [2.397, 0.343]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [0.685, -0.343]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [-1.370, 0.000]}
  - {shape: {box: [3.425, 0.685, 0.4]}, pose: [-2.740, 0.685]}
  - {shape: {box: [1.370, 2.740, 0.4]}, pose: [0.343, 1.712]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-1.370, 1.712]}
  - {shape: {box: [1.370, 1.370, 0.4]}, pose: [5.138, 1.712]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [-3.425, 2.055]}
  - {shape: {box: [1.370, 0.685, 0.4]}, pose: [-3.768, 2.740]}
  - {shape: {box: [1.370, 0.685, 0.4]}, pose: [-1.713, 2.740]}
  - {shape: {box: [4.110, 0.685, 0.4]}, pose: [3.767, 2.740]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-3.425, 3.767]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [0.685, 3.767]}
  - {shape: {box: [1.370, 1.370, 0.4]}, pose: [5.138, 3.767]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [-1.370, 4.110]}
  - {shape: {box: [0.685, 0.685, 0.4]}, pose: [2.740, 4.110]}
  - {shape: {box: [11.645, 1.370, 0.4]}, pose: [0.000, 5.138]}
