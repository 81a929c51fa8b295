# sofa_test2_005: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000005: agent_radius=0.130 box=0.487x0.231 doorway=0.300 wall=0.278 yaw=1.660 rooms=1.370+1.387x1.370
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.465 m along y, more than the 0.300 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.722 m) puts it wholly past the wall
name: sofa_test2_005_2dof
bounds: [-1.815, -0.835, 1.520, 0.835]
robot: robots/disc_agent_r130.urdf
agent_start: [0.192, -0.224]
object: {name: bar, shape: {box: [0.487, 0.231, 0.100]}, start: [0.685, 0.259, 1.660], mass: 0.3}
goal: {center: [-0.872, 0.358], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.235, 0.100, 0.300]}, pose: [-0.147, 0.735]}
  - {shape: {box: [3.235, 0.100, 0.300]}, pose: [-0.147, -0.735]}
  - {shape: {box: [0.100, 1.370, 0.300]}, pose: [1.420, -0.000]}
  - {shape: {box: [0.100, 1.370, 0.300]}, pose: [-1.715, -0.000]}
  - {shape: {box: [0.278, 0.177, 0.300]}, pose: [-0.139, 0.597]}
  - {shape: {box: [0.278, 0.893, 0.300]}, pose: [-0.139, -0.239]}
