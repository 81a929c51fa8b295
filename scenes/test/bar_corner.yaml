# Piano movers (issue 30): a bar (1.0 x 0.1 m) in an L-shaped corridor 0.5 m wide. The bar cannot
# enter the vertical leg unless it is turned by about 90 degrees on the way round the corner: the yaw
# disc (robots/disc_agent_yaw.urdf) turns what it carries; the 2-DoF disc on the same corridor
# (bar_corner_2dof.yaml) cannot solve it.
name: bar_corner
bounds: [-2.4, -0.7, 0.7, 2.4]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-2.0, -0.07]
object:
  shape: {box: [1.0, 0.1, 0.1]}
  start: [-1.2, 0.14]
  mass: 0.3
goal: {center: [-0.1, 1.5], size: [0.3, 0.5]}
obstacles:
  - {shape: {box: [2.6, 0.1, 0.3]}, pose: [-1.0, -0.3]}    # outer wall of the horizontal leg
  - {shape: {box: [2.05, 0.1, 0.3]}, pose: [-1.275, 0.3]}  # inner wall of the horizontal leg
  - {shape: {box: [0.1, 2.6, 0.3]}, pose: [0.3, 1.0]}      # outer wall of the vertical leg
  - {shape: {box: [0.1, 2.05, 0.3]}, pose: [-0.3, 1.275]}  # inner wall of the vertical leg
  - {shape: {box: [0.1, 0.7, 0.3]}, pose: [-2.35, 0.0]}    # end of the horizontal leg
  - {shape: {box: [0.7, 0.1, 0.3]}, pose: [0.0, 2.35]}     # end of the vertical leg
