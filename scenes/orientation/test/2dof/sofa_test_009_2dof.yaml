# sofa_test_009: orientation test problem of `regrasp scenes --family sofa --set test`. The 2-DoF twin.
# sofa seed 1000009: agent_radius=0.220 box=0.841x0.311 doorway=0.480 wall=0.149 yaw=1.418 rooms=1.854+1.741x1.854
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.803 m along y, more than the 0.480 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.770 m) puts it wholly past the wall
name: sofa_test_009_2dof
bounds: [-2.040, -1.077, 2.004, 1.077]
robot: robots/disc_agent_r220.urdf
agent_start: [0.606, -0.337]
object: {name: bar, shape: {box: [0.841, 0.311, 0.100]}, start: [0.927, 0.378, -1.418], mass: 0.3}
goal: {center: [-0.920, -0.434], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.944, 0.100, 0.300]}, pose: [-0.018, -0.977]}
  - {shape: {box: [3.944, 0.100, 0.300]}, pose: [-0.018, 0.977]}
  - {shape: {box: [0.100, 1.854, 0.300]}, pose: [1.904, 0.000]}
  - {shape: {box: [0.100, 1.854, 0.300]}, pose: [-1.940, 0.000]}
  - {shape: {box: [0.149, 0.253, 0.300]}, pose: [-0.075, -0.801]}
  - {shape: {box: [0.149, 1.121, 0.300]}, pose: [-0.075, 0.367]}
