# sofa_test3_003: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000003: agent_radius=0.120 box=0.540x0.341 doorway=0.405 wall=0.131 yaw=1.438 rooms=1.568+1.440x1.568
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.405 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.601 m) puts it wholly past the wall
name: sofa_test3_003_2dof
bounds: [-1.721, -0.934, 1.718, 0.934]
robot: robots/disc_agent_r120.urdf
agent_start: [0.627, 0.586]
object: {name: bar, shape: {box: [0.540, 0.341, 0.100]}, start: [0.784, -0.209, 1.438], mass: 0.3}
goal: {center: [-0.751, 0.021], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.339, 0.100, 0.300]}, pose: [-0.001, 0.834]}
  - {shape: {box: [3.339, 0.100, 0.300]}, pose: [-0.001, -0.834]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [1.618, -0.000]}
  - {shape: {box: [0.100, 1.568, 0.300]}, pose: [-1.621, -0.000]}
  - {shape: {box: [0.131, 0.561, 0.300]}, pose: [-0.066, 0.504]}
  - {shape: {box: [0.131, 0.603, 0.300]}, pose: [-0.066, -0.483]}
