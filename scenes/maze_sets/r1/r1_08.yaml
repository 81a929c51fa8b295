# r1_08: maze problem of `regrasp mazes --seed 1` (candidate 21, seed 43953720801160054).
# Corridors one cell wide, 2 x 2 rooms at the corners and ends; min_regrasps 1 in a regrasp map at voxel 0.025 m.
# Layout (8 x 8 cells of 0.500 m; '#' wall block):
#   .#######
#   ..#..###
#   .....###
#   ####.##.
#   ####.##.
#   ####.##.
#   ###..#..
#   ###.....
name: r1_08
bounds: [-2.000, -2.000, 2.000, 2.000]
robot: ../../../robots/disc_agent_r20.urdf
agent_start: [-0.250, 1.250]
object:
  shape: {box: [0.25, 0.25, 0.2]}
  start: [0.250, -1.750]
goal: {center: [-1.750, 0.750], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [0.250, 1.750]}
  - {shape: {box: [0.50, 0.50, 0.4]}, pose: [-0.750, 1.250]}
  - {shape: {box: [1.50, 0.50, 0.4]}, pose: [1.250, 1.250]}
  - {shape: {box: [1.50, 0.50, 0.4]}, pose: [1.250, 0.750]}
  - {shape: {box: [2.00, 0.50, 0.4]}, pose: [-1.000, 0.250]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [1.000, 0.250]}
  - {shape: {box: [2.00, 0.50, 0.4]}, pose: [-1.000, -0.250]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [1.000, -0.250]}
  - {shape: {box: [2.00, 0.50, 0.4]}, pose: [-1.000, -0.750]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [1.000, -0.750]}
  - {shape: {box: [1.50, 0.50, 0.4]}, pose: [-1.250, -1.250]}
  - {shape: {box: [0.50, 0.50, 0.4]}, pose: [0.750, -1.250]}
  - {shape: {box: [1.50, 0.50, 0.4]}, pose: [-1.250, -1.750]}
