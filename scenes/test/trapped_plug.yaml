# Test scene (issue 29): a plug trapped in a chamber of the only doorway, infeasible by construction.
# The wall (x in [-0.17, 0.17]) has a channel 0.40 m wide at y = 0 holding a chamber 0.2 m long and
# 0.50 m wide; the plug (0.196 x 0.496 m) fills the chamber with 2 mm play and is wider than the
# channel on both sides, so it cannot leave, and nothing passes it (agent radius 0.15 m). The target
# must go from the left room to the right one: the planner must report it unsolved.
name: trapped_plug
bounds: [-1.5, -1.2, 1.5, 1.2]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.1, -0.8]
object: {name: target, shape: {box: [0.2, 0.2, 0.2]}, start: [-1.0, 0.6]}
goal: {center: [1.0, 0.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [0.34, 0.95, 0.4]}, pose: [0.0, -0.725]}   # below the channel and chamber
  - {shape: {box: [0.34, 0.95, 0.4]}, pose: [0.0, 0.725]}    # above them
  - {shape: {box: [0.07, 0.05, 0.4]}, pose: [-0.135, -0.225]}  # the channel's lips round the chamber
  - {shape: {box: [0.07, 0.05, 0.4]}, pose: [0.135, -0.225]}
  - {shape: {box: [0.07, 0.05, 0.4]}, pose: [-0.135, 0.225]}
  - {shape: {box: [0.07, 0.05, 0.4]}, pose: [0.135, 0.225]}
movables:
  - {name: plug, shape: {box: [0.196, 0.496, 0.2]}, start: [0.0, 0.0]}
