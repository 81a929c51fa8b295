# sofa_test_006: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000006: agent_radius=0.200 box=0.544x0.258 doorway=0.440 wall=0.264 yaw=1.382 rooms=1.566+1.444x1.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.520 m along y, more than the 0.440 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.736 m) puts it wholly past the wall
name: sofa_test_006_2dof
bounds: [-1.858, -0.933, 1.716, 0.933]
robot: robots/disc_agent_r200.urdf
agent_start: [1.284, -0.325]
object: {name: bar, shape: {box: [0.544, 0.258, 0.100]}, start: [0.783, 0.176, -1.382], mass: 0.3}
goal: {center: [-0.886, -0.184], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.474, 0.100, 0.300]}, pose: [-0.071, -0.833]}
  - {shape: {box: [3.474, 0.100, 0.300]}, pose: [-0.071, 0.833]}
  - {shape: {box: [0.100, 1.566, 0.300]}, pose: [1.616, 0.000]}
  - {shape: {box: [0.100, 1.566, 0.300]}, pose: [-1.758, 0.000]}
  - {shape: {box: [0.264, 0.379, 0.300]}, pose: [-0.132, -0.594]}
  - {shape: {box: [0.264, 0.747, 0.300]}, pose: [-0.132, 0.410]}
