# Piano movers (issue 30): a bar (1.0 x 0.1 m) in an L-shaped corridor 0.5 m wide, as bar_corner.yaml
# but turning left and with the bar off the corridor's centre line, so that the agent can hold it by
# its long side (agent and bar 0.4 m across): one grasp turns it round the corner (bar_corner.yaml's
# bar lies on the centre line, where only its ends can be grasped, and needs a regrasp). The bar
# enters the vertical leg only turned: the yaw disc (robots/disc_agent_yaw.urdf) turns what it
# carries; the 2-DoF disc (bar_corner_side_2dof.yaml) cannot.
name: bar_corner_side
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
