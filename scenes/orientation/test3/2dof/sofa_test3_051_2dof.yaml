# sofa_test3_051: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000052: agent_radius=0.180 box=0.569x0.289 doorway=0.400 wall=0.184 yaw=1.459 rooms=1.598+1.469x1.598
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.543 m along y, more than the 0.400 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.668 m) puts it wholly past the wall
name: sofa_test3_051_2dof
bounds: [-1.748, -0.949, 1.803, 0.949]
robot: robots/disc_agent_r180.urdf
agent_start: [-0.284, 0.302]
object: {name: bar, shape: {box: [0.569, 0.289, 0.100]}, start: [-0.799, 0.053, -1.459], mass: 0.3}
goal: {center: [0.819, -0.210], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [0.027, 0.849]}
  - {shape: {box: [3.451, 0.100, 0.300]}, pose: [0.027, -0.849]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [-1.648, -0.000]}
  - {shape: {box: [0.100, 1.598, 0.300]}, pose: [1.703, -0.000]}
  - {shape: {box: [0.184, 0.809, 0.300]}, pose: [0.092, 0.395]}
  - {shape: {box: [0.184, 0.389, 0.300]}, pose: [0.092, -0.605]}
