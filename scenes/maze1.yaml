# Maze1: corridors one cell (0.5 m) wide joined by rooms of 2 x 2 cells. The agent (0.4 m) fits in a
# corridor and so does the object (0.25 m), but not the two side by side: the agent can only push or
# pull the object along a corridor, and must change grasps in the room at every corner the object
# turns; the rooms leave the agent space to walk round the object. One corner: one regrasp.
# Layout (8 x 8 cells of 0.50 m; '#' wall block):
#   ..######
#   ..######
#   .#######
#   .#######
#   ..######
#   ........
#   ######..
#   ######..
name: maze1
bounds: [-2.0, -2.0, 2.0, 2.0]
robot: ../robots/disc_agent_r20.urdf
agent_start: [-1.250, 1.750]
object:
  shape: {box: [0.25, 0.25, 0.2]}
  start: [-1.750, 1.750]
goal: {center: [1.750, -1.250], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, 1.750]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, 1.250]}
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [0.250, 0.750]}
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [0.250, 0.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, -0.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [-0.500, -1.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [-0.500, -1.750]}
