# sofa_dev_009: orientation dev problem of `regrasp scenes --family sofa --set dev`. The 2-DoF twin.
# sofa seed 10: agent_radius=0.200 box=0.540x0.271 doorway=0.440 wall=0.273 yaw=1.292 rooms=1.586+1.440x1.586
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.516 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.743 m) puts it wholly past the wall
name: sofa_dev_009_2dof
bounds: [-1.863, -0.943, 1.736, 0.943]
robot: robots/disc_agent_r200.urdf
agent_start: [0.426, -0.534]
object: {name: bar, shape: {box: [0.540, 0.271, 0.100]}, start: [0.793, 0.076, -1.292], mass: 0.3}
goal: {center: [-0.893, -0.300], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.499, 0.100, 0.300]}, pose: [-0.064, -0.843]}
  - {shape: {box: [3.499, 0.100, 0.300]}, pose: [-0.064, 0.843]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [1.636, 0.000]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [-1.763, 0.000]}
  - {shape: {box: [0.273, 0.273, 0.300]}, pose: [-0.137, -0.657]}
  - {shape: {box: [0.273, 0.873, 0.300]}, pose: [-0.137, 0.357]}
