# yawed-maze_test3_027: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.930 rad is 1.812 rad from the start yaw -1.541 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000044: agent_radius=0.130 corridor=1.33 cell=0.346 shape=ell object=0.239x0.239 size=13 yaw=-1.541 goal_yaw=2.930 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   #..#..#..#..#
#   #.....#.....#
#   #.##.##.#####
#   #.##.##..#..#
#   #.##.##.....#
#   #.##.#####.##
#   #.##..#..#.##
#   #.##.....#.##
#   #.##.#####.##
#   #..#..####..#
#   #..#........#
#   #############
name: yawed-maze_test3_027_2dof
bounds: [-2.249, -2.249, 2.249, 2.249]
robot: robots/disc_agent_r130.urdf
agent_start: [1.384, 1.730]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.398333}}
  start: [1.384, -1.730, -1.541]
goal: {center: [-1.730, -0.692], size: [0.208, 0.208], yaw: 2.930, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.498, 0.346, 0.4]}, pose: [0.000, -2.076]}
  - {shape: {box: [0.346, 3.806, 0.4]}, pose: [-2.076, 0.000]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [-1.038, -1.557]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [2.076, -1.557]}
  - {shape: {box: [1.384, 0.346, 0.4]}, pose: [0.519, -1.384]}
  - {shape: {box: [0.692, 2.422, 0.4]}, pose: [-1.211, 0.000]}
  - {shape: {box: [1.730, 0.346, 0.4]}, pose: [0.346, -1.038]}
  - {shape: {box: [0.692, 1.384, 0.4]}, pose: [1.903, -0.519]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [1.038, -0.519]}
  - {shape: {box: [0.346, 0.346, 0.4]}, pose: [0.000, -0.346]}
  - {shape: {box: [1.730, 0.346, 0.4]}, pose: [0.346, 0.000]}
  - {shape: {box: [0.692, 1.038, 0.4]}, pose: [-0.173, 0.692]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [2.076, 0.519]}
  - {shape: {box: [0.346, 0.346, 0.4]}, pose: [1.038, 0.692]}
  - {shape: {box: [1.730, 0.346, 0.4]}, pose: [1.384, 1.038]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [0.000, 1.557]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [2.076, 1.557]}
  - {shape: {box: [0.346, 0.346, 0.4]}, pose: [-1.038, 1.730]}
  - {shape: {box: [0.346, 0.346, 0.4]}, pose: [1.038, 1.730]}
  - {shape: {box: [4.498, 0.346, 0.4]}, pose: [0.000, 2.076]}
