# sofa_test_066: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000067: agent_radius=0.110 box=0.411x0.179 doorway=0.260 wall=0.290 yaw=1.637 rooms=1.212+1.311x1.212
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.393 m along y, more than the 0.260 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.696 m) puts it wholly past the wall
name: sofa_test_066_2dof
bounds: [-1.751, -0.756, 1.362, 0.756]
robot: robots/disc_agent_r110.urdf
agent_start: [0.966, -0.210]
object: {name: bar, shape: {box: [0.411, 0.179, 0.100]}, start: [0.606, 0.270, 1.637], mass: 0.3}
goal: {center: [-0.845, -0.174], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.013, 0.100, 0.300]}, pose: [-0.195, 0.656]}
  - {shape: {box: [3.013, 0.100, 0.300]}, pose: [-0.195, -0.656]}
  - {shape: {box: [0.100, 1.212, 0.300]}, pose: [1.262, -0.000]}
  - {shape: {box: [0.100, 1.212, 0.300]}, pose: [-1.651, -0.000]}
  - {shape: {box: [0.290, 0.650, 0.300]}, pose: [-0.145, 0.281]}
  - {shape: {box: [0.290, 0.302, 0.300]}, pose: [-0.145, -0.455]}
