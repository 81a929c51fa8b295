# Test scene for the grid reasoning of the blocker search (issue 29): three boxes stand one behind the
# other in a corridor 0.40 m wide and 1.6 m long between two rooms (agent radius 0.15 m, boxes 0.34 m,
# 3 cm play per side, so the agent passes none of them). They must come out nearest first, each
# pulled back into the left room (1.5 x 3 m) and set down beside the mouth. The target (0.2 m) starts
# in the left room, the goal is in the right one. Feasible by construction.
name: boxes_in_row
bounds: [-2.3, -1.5, 2.3, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.9, -1.0]
object: {name: target, shape: {box: [0.2, 0.2, 0.2]}, start: [-1.9, 0.8]}
goal: {center: [1.7, 0.5], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [1.6, 1.3, 0.4]}, pose: [0.0, -0.85]}   # below the corridor
  - {shape: {box: [1.6, 1.3, 0.4]}, pose: [0.0, 0.85]}    # above it
movables:
  - {name: box1, shape: {box: [0.34, 0.34, 0.2]}, start: [-0.55, 0.0]}
  - {name: box2, shape: {box: [0.34, 0.34, 0.2]}, start: [-0.05, 0.0]}
  - {name: box3, shape: {box: [0.34, 0.34, 0.2]}, start: [0.45, 0.0]}
