# The disc agent with a yaw joint (robots/disc_agent_yaw.urdf) on tests' basic scene: it plans as the
# 2-DoF disc does with its yaw held at 0; PLAN.json waypoints are [t, x, y, yaw].
name: yaw_agent
bounds: [-1.0, -1.0, 1.0, 1.0]
robot: ../../robots/disc_agent_yaw.urdf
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
