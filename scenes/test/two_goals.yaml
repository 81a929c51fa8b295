# Test scene with two targets into one place (DESIGN.md 2b `goals:`): a pocket along the top wall,
# open to the east, holds both boxes only if the first goes to its far (west) end. Agent radius 0.15 m.
name: two_goals
bounds: [-1.2, -1.0, 1.2, 1.2]
robot: ../../robots/disc_agent.urdf
agent_start: [0.0, -0.2]
object: {name: a, shape: {box: [0.25, 0.25, 0.1]}, start: [0.6, -0.4]}
movables:
  - {name: b, shape: {box: [0.25, 0.25, 0.1]}, start: [-0.5, -0.5]}
goals:
  - {object: a, center: [-0.6, 0.9], size: [1.0, 0.2]}
  - {object: b, center: [-0.6, 0.9], size: [1.0, 0.2]}
obstacles:
  - {shape: {box: [1.4, 0.1, 0.3]}, pose: [-0.5, 0.55]}
