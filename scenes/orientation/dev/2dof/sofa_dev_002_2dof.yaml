# sofa_dev_002: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 3: agent_radius=0.110 box=0.406x0.189 doorway=0.260 wall=0.139 yaw=1.637 rooms=1.222+1.306x1.222
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.388 m along y, more than the 0.260 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.542 m) puts it wholly past the wall
name: sofa_dev_002_2dof
bounds: [-1.372, -0.761, 1.595, 0.761]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.036, 0.268]
object: {name: bar, shape: {box: [0.406, 0.189, 0.100]}, start: [-0.611, 0.341, -1.637], mass: 0.3}
goal: {center: [0.692, -0.187], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [2.867, 0.100, 0.300]}, pose: [0.112, 0.661]}
  - {shape: {box: [2.867, 0.100, 0.300]}, pose: [0.112, -0.661]}
  - {shape: {box: [0.100, 1.222, 0.300]}, pose: [-1.272, -0.000]}
  - {shape: {box: [0.100, 1.222, 0.300]}, pose: [1.495, -0.000]}
  - {shape: {box: [0.139, 0.668, 0.300]}, pose: [0.070, 0.277]}
  - {shape: {box: [0.139, 0.294, 0.300]}, pose: [0.070, -0.464]}
