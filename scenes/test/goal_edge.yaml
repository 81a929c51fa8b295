# Regression scene: a goal strip (2 cm tall) whose only map cell centres lie on its edge, 1 mm
# inside it. The regrasp map marks the areas through that row as goal areas, but no cell centre lies
# in the goal the planners aim for (the goal shrunk by 5 mm, so the object ends inside it), so the
# map's placement (the best cell of the area) is outside it. Planners must then place in the goal
# itself; placing at the cell centre left the object in the goal area but outside the goal, and the
# search repeated that move until the time limit (first seen on a public puzzle, auto_a11_6).
# The layout is Maze1's (one corner, one regrasp; the map grid at 0.05 m has cell centres on
# y = -1.85 + 0.05 i, so y = -1.25 is a row of centres).
name: goal_edge
bounds: [-2.0, -2.0, 2.0, 2.0]
robot: ../../robots/disc_agent_r20.urdf
agent_start: [-1.250, 1.750]
object:
  shape: {box: [0.25, 0.25, 0.2]}
  start: [-1.750, 1.750]
goal: {center: [1.500, -1.241], size: [0.3, 0.02]}
obstacles:
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, 1.750]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, 1.250]}
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [0.250, 0.750]}
  - {shape: {box: [3.50, 0.50, 0.4]}, pose: [0.250, 0.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [0.500, -0.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [-0.500, -1.250]}
  - {shape: {box: [3.00, 0.50, 0.4]}, pose: [-0.500, -1.750]}
