# sofa_test_015: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000015: agent_radius=0.200 box=0.540x0.216 doorway=0.440 wall=0.126 yaw=1.421 rooms=1.492+1.440x1.492
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.596 m) puts it wholly past the wall
name: sofa_test_015_2dof
bounds: [-1.642, -0.896, 1.716, 0.896]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.513, -0.350]
object: {name: bar, shape: {box: [0.540, 0.216, 0.100]}, start: [-0.746, 0.352, -1.421], mass: 0.3}
goal: {center: [0.746, -0.239], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.258, 0.100, 0.300]}, pose: [0.037, 0.796]}
  - {shape: {box: [3.258, 0.100, 0.300]}, pose: [0.037, -0.796]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [-1.542, -0.000]}
  - {shape: {box: [0.100, 1.492, 0.300]}, pose: [1.616, -0.000]}
  - {shape: {box: [0.126, 0.765, 0.300]}, pose: [0.063, 0.364]}
  - {shape: {box: [0.126, 0.287, 0.300]}, pose: [0.063, -0.603]}
