# scenes/test/bar_corner.yaml with the 2-DoF disc (robots/disc_agent.urdf): it cannot turn the bar, and
# no translation takes a 1.0 m bar round the corner of a 0.5 m corridor, so the problem is infeasible
# (regrasp plan: exit 1 with the reason; the 2-D map has no start-to-goal path).
name: bar_corner_2dof
bounds: [-2.0, -0.9, 0.9, 2.0]
robot: ../../robots/disc_agent.urdf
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
