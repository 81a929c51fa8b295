# Test scene for the agent's way out (issue 15, planners/escape.h): the agent (radius 0.15 m) starts
# in the bottom-left corner, shut in by two movable bars: the lid above it (0.175 m below a static
# shelf, 5 cm from the left bound) and the door on its right (7.5 cm from a static post). Neither
# can be carried far from inside, so neither can be parked; carrying the door up about 0.3 m opens
# a gap below it for the agent. The target waits in the open top-right corner.
name: shut_in
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.2, -1.2]
object:
  name: target
  shape: {box: [0.2, 0.2, 0.1]}
  start: [1.0, 1.0]
goal: {center: [1.0, -1.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [0.9, 0.1, 0.3]}, pose: [-1.05, -0.5]}    # the shelf above the lid
  - {shape: {box: [0.1, 0.5, 0.3]}, pose: [-0.25, -0.75]}   # the post right of the door
movables:
  - {name: lid, shape: {box: [0.9, 0.15, 0.1]}, start: [-1.0, -0.8]}
  - {name: door, shape: {box: [0.15, 0.9, 0.1]}, start: [-0.45, -1.0]}
