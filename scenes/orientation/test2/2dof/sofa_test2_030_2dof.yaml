# sofa_test2_030: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000031: agent_radius=0.120 box=0.667x0.308 doorway=0.396 wall=0.226 yaw=1.585 rooms=1.586+1.567x1.586
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.637 m along y, more than the 0.396 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.760 m) puts it wholly past the wall
name: sofa_test2_030_2dof
bounds: [-1.736, -0.943, 1.943, 0.943]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.080, 0.208]
object: {name: bar, shape: {box: [0.667, 0.308, 0.100]}, start: [-0.793, -0.306, 1.585], mass: 0.3}
goal: {center: [0.910, -0.037], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.579, 0.100, 0.300]}, pose: [0.103, -0.843]}
  - {shape: {box: [3.579, 0.100, 0.300]}, pose: [0.103, 0.843]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [-1.636, 0.000]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [1.843, 0.000]}
  - {shape: {box: [0.226, 0.558, 0.300]}, pose: [0.113, -0.514]}
  - {shape: {box: [0.226, 0.632, 0.300]}, pose: [0.113, 0.477]}
