# A bar (0.9 x 0.1 m) that starts turned by 0.6 rad (34 degrees) and must reach the goal with that yaw
# (DESIGN.md 2b): the 2-DoF disc carries it without turning it, round the end of a wall. Its start yaw
# is part of its rigid shape; the goal's yaw (0.6 +- 0.2 rad) is met at the start, so it plans as
# without it.
name: turned_bar
bounds: [-2.0, -1.5, 2.0, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.5, -1.0]
object:
  shape: {box: [0.9, 0.1, 0.1]}
  start: [-1.0, 0.5, 0.6]
goal: {center: [1.2, 0.5], size: [0.3, 0.3], yaw: 0.6, yaw_tolerance: 0.2}
obstacles:
  - {shape: {box: [0.1, 1.6, 0.3]}, pose: [0.0, 0.7]}
