# sofa_test3_034: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000035: agent_radius=0.140 box=0.687x0.311 doorway=0.405 wall=0.188 yaw=1.472 rooms=1.634+1.587x1.634
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.656 m along y, more than the 0.405 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.732 m) puts it wholly past the wall
name: sofa_test3_034_2dof
bounds: [-1.784, -0.967, 1.925, 0.967]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.265, 0.575]
object: {name: bar, shape: {box: [0.687, 0.311, 0.100]}, start: [-0.817, -0.069, 1.472], mass: 0.3}
goal: {center: [0.882, -0.332], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.609, 0.100, 0.300]}, pose: [0.071, -0.867]}
  - {shape: {box: [3.609, 0.100, 0.300]}, pose: [0.071, 0.867]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [-1.684, 0.000]}
  - {shape: {box: [0.100, 1.634, 0.300]}, pose: [1.825, 0.000]}
  - {shape: {box: [0.188, 0.283, 0.300]}, pose: [0.094, -0.676]}
  - {shape: {box: [0.188, 0.946, 0.300]}, pose: [0.094, 0.344]}
