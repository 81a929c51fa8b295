# r2_20: maze problem of `regrasp mazes --seed 1` (candidate 57, seed 1351922391618441948).
# Corridors one cell wide, 2 x 2 rooms at the corners and ends; min_regrasps 2 in a regrasp map at voxel 0.025 m.
# Layout (8 x 8 cells of 0.500 m; '#' wall block):
#   ########
#   ########
#   ##......
#   ######..
#   #######.
#   ##......
#   ##..##..
#   ###.####
name: r2_20
bounds: [-2.000, -2.000, 2.000, 2.000]
robot: ../../../robots/disc_agent_r20.urdf
agent_start: [1.250, -1.250]
object:
  shape: {box: [0.25, 0.25, 0.2]}
  start: [1.750, 0.750]
goal: {center: [-0.250, -1.750], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [4.00, 0.50, 0.4]}, pose: [0.000, 1.750]}
  - {shape: {box: [4.00, 0.50, 0.4]}, pose: [0.000, 1.250]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [-1.500, 0.750]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [-0.500, 0.250]}
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [-0.250, -0.250]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [-1.500, -0.750]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [-1.500, -1.250]}
  - {shape: {box: [1.00, 0.50, 0.4]}, pose: [0.500, -1.250]}
  - {shape: {box: [1.50, 0.50, 0.4]}, pose: [-1.250, -1.750]}
  - {shape: {box: [2.00, 0.50, 0.4]}, pose: [1.000, -1.750]}
