# maze_test_024: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000024: agent_radius=0.180 corridor=1.37 cell=0.493 shape=stick aspect=3 object=0.095x0.286 size=11
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..####..##
#   #........##
#   #.#########
#   #..#..#..##
#   #.....#..##
#   #.##.##.###
#   #..#..#..##
#   #..#.....##
#   ###########
name: maze_test_024
bounds: [-2.712, -2.712, 2.712, 2.712]
robot: robots/disc_agent_r180.urdf
agent_start: [0.986, -0.986]
object:
  shape: {box: [0.095, 0.286, 0.200]}
  start: [-0.493, -0.493]
goal: {center: [-1.972, -1.972], size: [0.296, 0.296]}
obstacles:
  - {shape: {box: [5.423, 0.493, 0.4]}, pose: [0.000, -2.465]}
  - {shape: {box: [0.493, 3.944, 0.4]}, pose: [-2.465, -0.247]}
  - {shape: {box: [0.493, 0.986, 0.4]}, pose: [-0.986, -1.726]}
  - {shape: {box: [0.986, 0.986, 0.4]}, pose: [2.218, -1.726]}
  - {shape: {box: [0.493, 0.493, 0.4]}, pose: [0.493, -1.479]}
  - {shape: {box: [0.986, 0.493, 0.4]}, pose: [-1.232, -0.986]}
  - {shape: {box: [0.986, 0.493, 0.4]}, pose: [0.247, -0.986]}
  - {shape: {box: [1.479, 0.493, 0.4]}, pose: [1.972, -0.986]}
  - {shape: {box: [0.493, 0.986, 0.4]}, pose: [0.493, -0.247]}
  - {shape: {box: [0.986, 0.986, 0.4]}, pose: [2.218, -0.247]}
  - {shape: {box: [0.493, 0.493, 0.4]}, pose: [-0.986, 0.000]}
  - {shape: {box: [4.437, 0.493, 0.4]}, pose: [0.493, 0.493]}
  - {shape: {box: [0.986, 0.986, 0.4]}, pose: [2.218, 1.232]}
  - {shape: {box: [1.972, 0.493, 0.4]}, pose: [-0.247, 1.479]}
  - {shape: {box: [5.423, 0.986, 0.4]}, pose: [0.000, 2.218]}
