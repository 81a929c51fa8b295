# sofa_test_032: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000033: agent_radius=0.130 box=0.586x0.320 doorway=0.372 wall=0.114 yaw=1.336 rooms=1.574+1.486x1.574
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.560 m along y, more than the 0.372 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.607 m) puts it wholly past the wall
name: sofa_test_032_2dof
bounds: [-1.724, -0.937, 1.750, 0.937]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.617, 0.506]
object: {name: bar, shape: {box: [0.586, 0.320, 0.100]}, start: [-0.787, -0.244, -1.336], mass: 0.3}
goal: {center: [0.757, -0.018], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.374, 0.100, 0.300]}, pose: [0.013, 0.837]}
  - {shape: {box: [3.374, 0.100, 0.300]}, pose: [0.013, -0.837]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [-1.624, -0.000]}
  - {shape: {box: [0.100, 1.574, 0.300]}, pose: [1.650, -0.000]}
  - {shape: {box: [0.114, 0.619, 0.300]}, pose: [0.057, 0.478]}
  - {shape: {box: [0.114, 0.583, 0.300]}, pose: [0.057, -0.496]}
