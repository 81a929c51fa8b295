# turned_bar_goal_turned.yaml with the yaw disc (robots/disc_agent_yaw.urdf): the bar starts at 0.6 rad
# and the goal asks for 0 (default tolerance 0.1 rad), so the agent must turn it by about -0.6 rad on the
# way round the end of the wall; the 2-DoF disc cannot (turned_bar_goal_turned.yaml: exit 1).
name: turned_bar_goal_turned_yaw
bounds: [-2.0, -1.5, 2.0, 1.5]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.5, -1.0]
object:
  shape: {box: [0.9, 0.1, 0.1]}
  start: [-1.0, 0.5, 0.6]
goal: {center: [1.2, 0.5], size: [0.3, 0.3], yaw: 0.0}
obstacles:
  - {shape: {box: [0.1, 1.6, 0.3]}, pose: [0.0, 0.7]}
