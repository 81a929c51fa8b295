# Development copy of bar_corner.yaml (issue 30) with corridors 0.55 m wide instead of 0.5 m: the same
# 1.0 x 0.1 m bar and yaw disc. One of the scenes the SE(2) map's turn weight was set on
# (planner/map/se2/se2_map.h Se2MapOptions::turn_weight); bar_corner.yaml itself is not one of them.
name: bar_corner_w055
bounds: [-2.0, -0.9, 0.9, 2.0]
robot: ../../robots/disc_agent_yaw.urdf
agent_start: [-1.7, -0.475]
object:
  shape: {box: [1.0, 0.1, 0.1]}
  start: [-1.0, -0.475, 0.0]
  mass: 0.3
goal: {center: [0.475, 1.2], size: [0.3, 0.3]}
obstacles:
  - {shape: {box: [2.9, 0.1, 0.3]}, pose: [-0.55, -0.8]}     # below the lower leg
  - {shape: {box: [0.1, 2.85, 0.3]}, pose: [0.8, 0.575]}     # right of the upper leg
  - {shape: {box: [0.1, 0.55, 0.3]}, pose: [-1.95, -0.475]}     # end of the lower leg
  - {shape: {box: [0.55, 0.1, 0.3]}, pose: [0.475, 1.95]}       # end of the upper leg
  - {shape: {box: [2.2, 2.2, 0.3]}, pose: [-0.9, 0.9]} # inside the L
