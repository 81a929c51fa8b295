# Test scene for `regrasp map`'s "why no path" line: the goal lies 1 m deep in a slot 0.25 m wide,
# which the 0.2 m box fits but the agent (0.3 m across) cannot enter, so no object position in the
# goal has a grasp the agent can hold.
name: goal_out_of_reach
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.0, -1.0]
object:
  shape: {box: [0.2, 0.2, 0.1]}
  start: [-1.0, 0.0]
goal: {center: [1.3, 1.075], size: [0.15, 0.15]}
obstacles:
  - {shape: {box: [1.2, 0.25, 0.3]}, pose: [0.9, 0.825]}   # below the slot
  - {shape: {box: [1.2, 0.3, 0.3]}, pose: [0.9, 1.35]}     # above it
