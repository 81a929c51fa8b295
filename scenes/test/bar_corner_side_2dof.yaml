# bar_corner_side.yaml with the 2-DoF disc (robots/disc_agent.urdf): it carries the bar without turning it,
# so the 1.0 m bar can never enter the 0.5 m vertical leg: `regrasp plan` exits 1 with the reason.
name: bar_corner_side_2dof
bounds: [-2.4, -0.7, 0.7, 2.4]
robot: ../../robots/disc_agent.urdf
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
