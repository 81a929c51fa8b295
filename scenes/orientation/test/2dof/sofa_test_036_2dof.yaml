# sofa_test_036: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000037: agent_radius=0.190 box=0.520x0.313 doorway=0.420 wall=0.167 yaw=1.597 rooms=1.632+1.420x1.632
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.497 m along y, more than the 0.420 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.627 m) puts it wholly past the wall
name: sofa_test_036_2dof
bounds: [-1.782, -0.966, 1.737, 0.966]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.322, 0.056]
object: {name: bar, shape: {box: [0.520, 0.313, 0.100]}, start: [-0.816, 0.266, 1.597], mass: 0.3}
goal: {center: [0.777, 0.257], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.419, 0.100, 0.300]}, pose: [-0.022, -0.866]}
  - {shape: {box: [3.419, 0.100, 0.300]}, pose: [-0.022, 0.866]}
  - {shape: {box: [0.100, 1.632, 0.300]}, pose: [-1.682, 0.000]}
  - {shape: {box: [0.100, 1.632, 0.300]}, pose: [1.637, 0.000]}
  - {shape: {box: [0.167, 0.863, 0.300]}, pose: [0.084, -0.384]}
  - {shape: {box: [0.167, 0.349, 0.300]}, pose: [0.084, 0.642]}
