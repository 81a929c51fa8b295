# maze_test2_010: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000010: agent_radius=0.100 corridor=1.27 cell=0.254 shape=ell object=0.152x0.152 size=11
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..#..#..##
#   #..#..#..##
#   #.##.##.###
#   #.##..#..##
#   #.##.....##
#   #.#####.###
#   #..####..##
#   #........##
#   ###########
name: maze_test2_010
bounds: [-1.397, -1.397, 1.397, 1.397]
robot: robots/disc_agent_r100.urdf
agent_start: [0.508, 0.000]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.253333}}
  start: [-1.016, -0.254]
goal: {center: [-0.254, -0.254], size: [0.152, 0.152]}
obstacles:
  - {shape: {box: [2.794, 0.254, 0.4]}, pose: [0.000, -1.270]}
  - {shape: {box: [0.254, 2.032, 0.4]}, pose: [-1.270, -0.127]}
  - {shape: {box: [0.508, 0.508, 0.4]}, pose: [1.143, -0.889]}
  - {shape: {box: [1.016, 0.254, 0.4]}, pose: [-0.127, -0.762]}
  - {shape: {box: [1.270, 0.254, 0.4]}, pose: [-0.254, -0.508]}
  - {shape: {box: [0.762, 0.254, 0.4]}, pose: [1.016, -0.508]}
  - {shape: {box: [0.508, 0.762, 0.4]}, pose: [-0.635, 0.000]}
  - {shape: {box: [0.508, 0.508, 0.4]}, pose: [1.143, -0.127]}
  - {shape: {box: [0.254, 0.254, 0.4]}, pose: [0.254, 0.000]}
  - {shape: {box: [0.508, 0.254, 0.4]}, pose: [0.127, 0.254]}
  - {shape: {box: [0.762, 0.254, 0.4]}, pose: [1.016, 0.254]}
  - {shape: {box: [0.254, 0.508, 0.4]}, pose: [-0.508, 0.635]}
  - {shape: {box: [0.254, 0.508, 0.4]}, pose: [0.254, 0.635]}
  - {shape: {box: [0.508, 0.508, 0.4]}, pose: [1.143, 0.635]}
  - {shape: {box: [2.794, 0.508, 0.4]}, pose: [0.000, 1.143]}
