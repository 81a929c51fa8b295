# sofa_dev_008: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 9: agent_radius=0.190 box=0.520x0.161 doorway=0.420 wall=0.249 yaw=1.481 rooms=1.374+1.420x1.374
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.709 m) puts it wholly past the wall
name: sofa_dev_008_2dof
bounds: [-1.819, -0.837, 1.524, 0.837]
robot: robots/disc_agent_r190.urdf
agent_start: [0.371, -0.414]
object: {name: bar, shape: {box: [0.520, 0.161, 0.100]}, start: [0.687, 0.105, -1.481], mass: 0.3}
goal: {center: [-0.859, -0.183], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.243, 0.100, 0.300]}, pose: [-0.147, -0.737]}
  - {shape: {box: [3.243, 0.100, 0.300]}, pose: [-0.147, 0.737]}
  - {shape: {box: [0.100, 1.374, 0.300]}, pose: [1.424, 0.000]}
  - {shape: {box: [0.100, 1.374, 0.300]}, pose: [-1.719, 0.000]}
  - {shape: {box: [0.249, 0.294, 0.300]}, pose: [-0.125, -0.540]}
  - {shape: {box: [0.249, 0.660, 0.300]}, pose: [-0.125, 0.357]}
