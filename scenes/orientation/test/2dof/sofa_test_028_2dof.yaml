# sofa_test_028: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000029: agent_radius=0.210 box=0.560x0.215 doorway=0.460 wall=0.289 yaw=1.443 rooms=1.518+1.460x1.518
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.535 m along y, more than the 0.460 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.769 m) puts it wholly past the wall
name: sofa_test_028_2dof
bounds: [-1.668, -0.909, 1.899, 0.909]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.333, -0.479]
object: {name: bar, shape: {box: [0.560, 0.215, 0.100]}, start: [-0.759, 0.059, 1.443], mass: 0.3}
goal: {center: [0.919, 0.120], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.467, 0.100, 0.300]}, pose: [0.115, -0.809]}
  - {shape: {box: [3.467, 0.100, 0.300]}, pose: [0.115, 0.809]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [-1.568, 0.000]}
  - {shape: {box: [0.100, 1.518, 0.300]}, pose: [1.799, 0.000]}
  - {shape: {box: [0.289, 0.649, 0.300]}, pose: [0.145, -0.435]}
  - {shape: {box: [0.289, 0.409, 0.300]}, pose: [0.145, 0.555]}
