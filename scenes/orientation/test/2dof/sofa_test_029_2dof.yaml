# sofa_test_029: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000030: agent_radius=0.210 box=0.560x0.207 doorway=0.460 wall=0.282 yaw=1.379 rooms=1.504+1.460x1.504
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.762 m) puts it wholly past the wall
name: sofa_test_029_2dof
bounds: [-1.654, -0.902, 1.892, 0.902]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.075, 0.247]
object: {name: bar, shape: {box: [0.560, 0.207, 0.100]}, start: [-0.752, -0.304, 1.379], mass: 0.3}
goal: {center: [0.912, -0.024], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.446, 0.100, 0.300]}, pose: [0.119, -0.802]}
  - {shape: {box: [3.446, 0.100, 0.300]}, pose: [0.119, 0.802]}
  - {shape: {box: [0.100, 1.504, 0.300]}, pose: [-1.554, 0.000]}
  - {shape: {box: [0.100, 1.504, 0.300]}, pose: [1.792, 0.000]}
  - {shape: {box: [0.282, 0.498, 0.300]}, pose: [0.141, -0.503]}
  - {shape: {box: [0.282, 0.546, 0.300]}, pose: [0.141, 0.479]}
