# A bar round a corner (issue 30): a 1.0 x 0.1 m bar lies along the lower leg of an L-shaped corridor
# 0.5 m wide and must reach the goal up the other leg. Turned by 90 degrees it fits either leg, but no
# translation takes it round the corner: the agent must turn it there (its diagonal room, 2 (0.5 sqrt 2
# - 0.1) = 1.21 m, leaves a 1.0 m bar about 0.2 m to turn in). The disc with a yaw joint
# (robots/disc_agent_yaw.urdf) turns what it carries; bar_corner_2dof.yaml is the same scene with the
# 2-DoF disc, for which it is infeasible.
name: bar_corner
bounds: [-2.0, -0.9, 0.9, 2.0]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.7, -0.5]
object:
  shape: {box: [1.0, 0.1, 0.1]}
  start: [-1.0, -0.5, 0.0]
  mass: 0.3
goal: {center: [0.5, 1.2], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [2.9, 0.1, 0.3]}, pose: [-0.55, -0.8]}     # below the lower leg
  - {shape: {box: [0.1, 2.85, 0.3]}, pose: [0.8, 0.575]}     # right of the upper leg
  - {shape: {box: [0.1, 0.5, 0.3]}, pose: [-1.95, -0.5]}     # end of the lower leg
  - {shape: {box: [0.5, 0.1, 0.3]}, pose: [0.5, 1.95]}       # end of the upper leg
  - {shape: {box: [2.25, 2.25, 0.3]}, pose: [-0.875, 0.875]} # inside the L
