# turned_bar with a goal yaw of 0 (default tolerance 0.1 rad): the bar starts at 0.6 rad, and no
# agent turns what it carries yet, so the goal is out of reach: `regrasp plan` exits 1 with a why
# line naming the turn (-0.6 rad), before any map is built.
name: turned_bar_goal_turned
bounds: [-2.0, -1.5, 2.0, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.5, -1.0]
object:
  shape: {box: [0.9, 0.1, 0.1]}
  start: [-1.0, 0.5, 0.6]
goal: {center: [1.2, 0.5], size: [0.3, 0.3], yaw: 0.0}
obstacles:
  - {shape: {box: [0.1, 1.6, 0.3]}, pose: [0.0, 0.7]}
