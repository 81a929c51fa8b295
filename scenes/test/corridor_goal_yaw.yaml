# A goal yaw no turn can meet (issue 30): a 0.6 x 0.1 m bar in a corridor 0.4 m wide, the goal asking it turned
# by 90 degrees. Without the yaw the bar is simply pushed there; no turn fits anywhere, so RMP must end
# exhausted with an empty plan (before the fix it reported the unturned plan's status, solved, with no phases).
name: corridor_goal_yaw
bounds: [-2.0, -0.3, 2.0, 0.3]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.6, 0.0]
object:
  shape: {box: [0.6, 0.1, 0.1]}
  start: [-0.9, 0.0]
  mass: 0.3
goal: {center: [1.0, 0.0], size: [0.3, 0.3], yaw: 1.5708, yaw_tolerance: 0.2}
obstacles:
  - {shape: {box: [4.2, 0.1, 0.3]}, pose: [0.0, 0.25]}
  - {shape: {box: [4.2, 0.1, 0.3]}, pose: [0.0, -0.25]}
  - {shape: {box: [0.1, 0.6, 0.3]}, pose: [-2.05, 0.0]}
  - {shape: {box: [0.1, 0.6, 0.3]}, pose: [2.05, 0.0]}
