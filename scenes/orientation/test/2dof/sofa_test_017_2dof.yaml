# sofa_test_017: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000017: agent_radius=0.220 box=0.580x0.239 doorway=0.480 wall=0.231 yaw=1.604 rooms=1.586+1.480x1.586
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.554 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.721 m) puts it wholly past the wall
name: sofa_test_017_2dof
bounds: [-1.861, -0.943, 1.736, 0.943]
robot: robots/disc_agent_r220.urdf
agent_start: [0.356, 0.485]
object: {name: bar, shape: {box: [0.580, 0.239, 0.100]}, start: [0.793, 0.051, -1.604], mass: 0.3}
goal: {center: [-0.871, 0.225], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.497, 0.100, 0.300]}, pose: [-0.063, -0.843]}
  - {shape: {box: [3.497, 0.100, 0.300]}, pose: [-0.063, 0.843]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [1.636, 0.000]}
  - {shape: {box: [0.100, 1.586, 0.300]}, pose: [-1.761, 0.000]}
  - {shape: {box: [0.231, 0.778, 0.300]}, pose: [-0.116, -0.404]}
  - {shape: {box: [0.231, 0.328, 0.300]}, pose: [-0.116, 0.629]}
