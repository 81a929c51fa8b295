# sofa_test3_045: orientation test3 problem of `regrasp scenes --family sofa --set test3`. The 2-DoF twin.
# sofa seed 3000046: agent_radius=0.250 box=0.640x0.155 doorway=0.540 wall=0.178 yaw=1.513 rooms=1.532+1.540x1.532
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.698 m) puts it wholly past the wall
name: sofa_test3_045_2dof
bounds: [-1.868, -0.916, 1.682, 0.916]
robot: robots/disc_agent_r250.urdf
agent_start: [1.033, -0.280]
object: {name: bar, shape: {box: [0.640, 0.155, 0.100]}, start: [0.766, 0.323, 1.513], mass: 0.3}
goal: {center: [-0.848, -0.030], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.450, 0.100, 0.300]}, pose: [-0.093, 0.816]}
  - {shape: {box: [3.450, 0.100, 0.300]}, pose: [-0.093, -0.816]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [1.582, -0.000]}
  - {shape: {box: [0.100, 1.532, 0.300]}, pose: [-1.768, -0.000]}
  - {shape: {box: [0.178, 0.526, 0.300]}, pose: [-0.089, 0.503]}
  - {shape: {box: [0.178, 0.466, 0.300]}, pose: [-0.089, -0.533]}
