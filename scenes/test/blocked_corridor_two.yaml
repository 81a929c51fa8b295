# Test scene for planning with blockers (issue 15): a 0.6 m corridor between two walls that the
# target must pass, with two 0.2 m boxes (the blockers) in it. Agent radius 0.15 m: with the
# blocker fixed there is no way through (0.2 m each side of it); the blocker must be carried out of
# the corridor first.
name: blocked_corridor_two
bounds: [-2.0, -1.0, 2.0, 1.0]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.6, 0.0]
object:
  name: target
  shape: {box: [0.1, 0.1, 0.1]}
  start: [-1.2, 0.0]
goal: {center: [1.4, 0.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [1.0, 0.7, 0.3]}, pose: [0.0, 0.65]}
  - {shape: {box: [1.0, 0.7, 0.3]}, pose: [0.0, -0.65]}
movables:
  - {name: block, shape: {box: [0.2, 0.2, 0.1]}, start: [-0.25, 0.0]}
  - {name: block2, shape: {box: [0.2, 0.2, 0.1]}, start: [0.25, 0.0]}
