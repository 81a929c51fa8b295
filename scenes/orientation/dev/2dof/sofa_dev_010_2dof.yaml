# sofa_dev_010: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 11: agent_radius=0.230 box=0.632x0.262 doorway=0.500 wall=0.297 yaw=1.829 rooms=1.670+1.532x1.670
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.604 m along y, more than the 0.500 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.813 m) puts it wholly past the wall
name: sofa_dev_010_2dof
bounds: [-1.820, -0.985, 1.979, 0.985]
robot: robots/disc_agent_r230.urdf
agent_start: [-0.362, 0.293]
object: {name: bar, shape: {box: [0.632, 0.262, 0.100]}, start: [-0.835, -0.402, 1.829], mass: 0.3}
goal: {center: [0.963, 0.336], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.699, 0.100, 0.300]}, pose: [0.080, -0.885]}
  - {shape: {box: [3.699, 0.100, 0.300]}, pose: [0.080, 0.885]}
  - {shape: {box: [0.100, 1.670, 0.300]}, pose: [-1.720, 0.000]}
  - {shape: {box: [0.100, 1.670, 0.300]}, pose: [1.879, 0.000]}
  - {shape: {box: [0.297, 0.921, 0.300]}, pose: [0.149, -0.374]}
  - {shape: {box: [0.297, 0.249, 0.300]}, pose: [0.149, 0.711]}
