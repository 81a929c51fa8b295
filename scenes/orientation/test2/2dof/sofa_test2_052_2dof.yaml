# sofa_test2_052: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000053: agent_radius=0.200 box=0.888x0.303 doorway=0.440 wall=0.192 yaw=1.586 rooms=1.842+1.788x1.842
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.848 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.836 m) puts it wholly past the wall
name: sofa_test2_052_2dof
bounds: [-1.992, -1.071, 2.130, 1.071]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.263, 0.030]
object: {name: bar, shape: {box: [0.888, 0.303, 0.100]}, start: [-0.921, 0.393, 1.586], mass: 0.3}
goal: {center: [0.986, 0.598], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [4.022, 0.100, 0.300]}, pose: [0.069, -0.971]}
  - {shape: {box: [4.022, 0.100, 0.300]}, pose: [0.069, 0.971]}
  - {shape: {box: [0.100, 1.842, 0.300]}, pose: [-1.892, 0.000]}
  - {shape: {box: [0.100, 1.842, 0.300]}, pose: [2.030, 0.000]}
  - {shape: {box: [0.192, 1.299, 0.300]}, pose: [0.096, -0.272]}
  - {shape: {box: [0.192, 0.103, 0.300]}, pose: [0.096, 0.869]}
