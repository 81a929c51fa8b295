# sofa_test3_007: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000007: agent_radius=0.120 box=0.885x0.333 doorway=0.406 wall=0.261 yaw=1.677 rooms=1.766+1.785x1.766
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.845 m along y, more than the 0.406 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.903 m) puts it wholly past the wall
name: sofa_test3_007_2dof
bounds: [-1.916, -1.033, 2.196, 1.033]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.585, -0.011]
object: {name: bar, shape: {box: [0.885, 0.333, 0.100]}, start: [-0.883, 0.137, 1.677], mass: 0.3}
goal: {center: [1.054, -0.045], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.012, 0.100, 0.300]}, pose: [0.140, -0.933]}
  - {shape: {box: [4.012, 0.100, 0.300]}, pose: [0.140, 0.933]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [-1.816, 0.000]}
  - {shape: {box: [0.100, 1.766, 0.300]}, pose: [2.096, 0.000]}
  - {shape: {box: [0.261, 0.635, 0.300]}, pose: [0.131, -0.566]}
  - {shape: {box: [0.261, 0.725, 0.300]}, pose: [0.131, 0.521]}
