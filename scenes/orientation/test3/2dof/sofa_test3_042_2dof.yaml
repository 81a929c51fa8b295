# sofa_test3_042: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000043: agent_radius=0.170 box=0.750x0.267 doorway=0.380 wall=0.103 yaw=1.486 rooms=1.652+1.650x1.652
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.716 m along y, more than the 0.380 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.678 m) puts it wholly past the wall
name: sofa_test3_042_2dof
bounds: [-1.802, -0.976, 1.903, 0.976]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.534, -0.495]
object: {name: bar, shape: {box: [0.750, 0.267, 0.100]}, start: [-0.826, 0.328, 1.486], mass: 0.3}
goal: {center: [0.828, -0.067], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.605, 0.100, 0.300]}, pose: [0.050, -0.876]}
  - {shape: {box: [3.605, 0.100, 0.300]}, pose: [0.050, 0.876]}
  - {shape: {box: [0.100, 1.652, 0.300]}, pose: [-1.702, 0.000]}
  - {shape: {box: [0.100, 1.652, 0.300]}, pose: [1.803, 0.000]}
  - {shape: {box: [0.103, 0.569, 0.300]}, pose: [0.052, -0.542]}
  - {shape: {box: [0.103, 0.703, 0.300]}, pose: [0.052, 0.475]}
