# Test scene for planning with blockers (issue 15): the target rests in a dead-end pocket (x 0-0.4 m)
# whose only entrance, a 0.4 m gap in its left wall, holds a 0.2 m box (the blocker). Agent radius
# 0.15 m. The free places nearest to the blocker in a straight line lie in the pocket, above and
# below the target, where the blocker cannot get past it (0.1 m on either side); the places it can
# reach are up the 0.65 m corridor on the left (which the agent's route fills) and beyond. After
# the pattern of SeGMan's pcg-1-hard.
name: blocked_pocket
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-0.7, 1.0]
object:
  name: target
  shape: {box: [0.2, 0.2, 0.1]}
  start: [0.2, -0.7]
goal: {center: [1.15, -1.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [0.45, 2.0, 0.3]}, pose: [-1.275, -0.5]}   # left of the corridor
  - {shape: {box: [0.65, 0.55, 0.3]}, pose: [-0.725, -1.225]} # the corridor's floor
  - {shape: {box: [0.4, 0.6, 0.3]}, pose: [-0.2, -1.2]}      # the pocket's left wall, below the gap
  - {shape: {box: [0.4, 1.0, 0.3]}, pose: [-0.2, 0.0]}       # and above it
  - {shape: {box: [0.4, 0.6, 0.3]}, pose: [0.2, 0.2]}        # the pocket's cap
  - {shape: {box: [0.4, 2.0, 0.3]}, pose: [0.6, -0.5]}       # the pocket's right wall
movables:
  - {name: block, shape: {box: [0.2, 0.2, 0.1]}, start: [-0.2, -0.7]}
