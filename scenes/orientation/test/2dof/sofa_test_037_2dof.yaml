# sofa_test_037: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000038: agent_radius=0.100 box=0.843x0.348 doorway=0.413 wall=0.236 yaw=1.826 rooms=1.730+1.743x1.730
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.805 m along y, more than the 0.413 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.857 m) puts it wholly past the wall
name: sofa_test_037_2dof
bounds: [-1.880, -1.015, 2.129, 1.015]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.609, -0.199]
object: {name: bar, shape: {box: [0.843, 0.348, 0.100]}, start: [-0.865, 0.358, -1.826], mass: 0.3}
goal: {center: [1.007, -0.188], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.909, 0.100, 0.300]}, pose: [0.125, 0.915]}
  - {shape: {box: [3.909, 0.100, 0.300]}, pose: [0.125, -0.915]}
  - {shape: {box: [0.100, 1.730, 0.300]}, pose: [-1.780, -0.000]}
  - {shape: {box: [0.100, 1.730, 0.300]}, pose: [2.029, -0.000]}
  - {shape: {box: [0.236, 0.847, 0.300]}, pose: [0.118, 0.442]}
  - {shape: {box: [0.236, 0.471, 0.300]}, pose: [0.118, -0.630]}
