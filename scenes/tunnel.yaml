# Tunnel: a slot through the dividing wall that the stick fits through (0.18 m) and the agent does not
# (0.30 m). The agent's own way round, a stepped passage, is too narrow for the stick to turn through.
# The stick must be pushed into the slot from the left, released where both ends stick out, and pulled
# out from the right: exactly one regrasp, in a window of about 0.2 m.
name: tunnel
bounds: [-2.0, -1.2, 2.0, 1.2]
robot: ../robots/disc_agent.urdf
agent_start: [-1.5, -0.8]
object:
  shape: {box: [0.9, 0.1, 0.1]}
  start: [-1.2, 0.6]
goal: {center: [1.4, 0.6], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [0.7, 0.81, 0.3]}, pose: [0.0, -0.795]}    # below the slot
  - {shape: {box: [0.7, 0.51, 0.3]}, pose: [0.0, 0.045]}     # between slot and passage
  - {shape: {box: [0.15, 0.4, 0.3]}, pose: [0.275, 0.5]}     # passage step, right
  - {shape: {box: [0.15, 0.4, 0.3]}, pose: [-0.275, 0.9]}    # passage step, left
  - {shape: {box: [0.7, 0.1, 0.3]}, pose: [0.0, 1.15]}       # above the passage
