# sofa_test_033: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000034: agent_radius=0.100 box=0.489x0.265 doorway=0.329 wall=0.166 yaw=1.847 rooms=1.378+1.389x1.378
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.467 m along y, more than the 0.329 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.611 m) puts it wholly past the wall
name: sofa_test_033_2dof
bounds: [-1.528, -0.839, 1.705, 0.839]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.957, -0.356]
object: {name: bar, shape: {box: [0.489, 0.265, 0.100]}, start: [-0.689, 0.019, -1.847], mass: 0.3}
goal: {center: [0.761, -0.153], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.133, 0.100, 0.300]}, pose: [0.089, 0.739]}
  - {shape: {box: [3.133, 0.100, 0.300]}, pose: [0.089, -0.739]}
  - {shape: {box: [0.100, 1.378, 0.300]}, pose: [-1.428, -0.000]}
  - {shape: {box: [0.100, 1.378, 0.300]}, pose: [1.605, -0.000]}
  - {shape: {box: [0.166, 0.678, 0.300]}, pose: [0.083, 0.350]}
  - {shape: {box: [0.166, 0.371, 0.300]}, pose: [0.083, -0.503]}
