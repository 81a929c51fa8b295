# Small test scene with boxes and cylinders only (agent radius 0.15 m): a wall with a gap, two posts.
name: basic
bounds: [-1.0, -1.0, 1.0, 1.0]
robot: ../../robots/disc_agent.urdf
agent_start: [-0.6, -0.6]
object:
  shape: {cylinder: [0.1, 0.1]}
  start: [0.0, -0.5]
  mass: 0.3
goal: {center: [0.5, 0.6], size: [0.2, 0.2]}
obstacles:
  - {shape: {box: [1.2, 0.1, 0.3]}, pose: [-0.4, 0.0]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.5, -0.3]}
  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.5, 0.2]}
