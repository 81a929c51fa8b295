# sofa_test_052: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000053: agent_radius=0.210 box=0.860x0.344 doorway=0.460 wall=0.140 yaw=1.820 rooms=1.902+1.760x1.902
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.821 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.770 m) puts it wholly past the wall
name: sofa_test_052_2dof
bounds: [-2.052, -1.101, 2.050, 1.101]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.298, 0.296]
object: {name: bar, shape: {box: [0.860, 0.344, 0.100]}, start: [-0.951, -0.432, -1.820], mass: 0.3}
goal: {center: [0.920, -0.121], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.002, 0.100, 0.300]}, pose: [-0.001, 1.001]}
  - {shape: {box: [4.002, 0.100, 0.300]}, pose: [-0.001, -1.001]}
  - {shape: {box: [0.100, 1.902, 0.300]}, pose: [-1.952, -0.000]}
  - {shape: {box: [0.100, 1.902, 0.300]}, pose: [1.950, -0.000]}
  - {shape: {box: [0.140, 0.842, 0.300]}, pose: [0.070, 0.530]}
  - {shape: {box: [0.140, 0.600, 0.300]}, pose: [0.070, -0.651]}
