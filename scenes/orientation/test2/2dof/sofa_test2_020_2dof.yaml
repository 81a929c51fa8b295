# sofa_test2_020: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000021: agent_radius=0.250 box=0.640x0.316 doorway=0.540 wall=0.126 yaw=1.784 rooms=1.800+1.540x1.800
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.611 m along y, more than the 0.540 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.646 m) puts it wholly past the wall
name: sofa_test2_020_2dof
bounds: [-1.950, -1.050, 1.816, 1.050]
robot: robots/disc_agent_r250.urdf
agent_start: [-0.343, -0.428]
object: {name: bar, shape: {box: [0.640, 0.316, 0.100]}, start: [-0.900, 0.063, 1.784], mass: 0.3}
goal: {center: [0.796, -0.338], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.666, 0.100, 0.300]}, pose: [-0.067, -0.950]}
  - {shape: {box: [3.666, 0.100, 0.300]}, pose: [-0.067, 0.950]}
  - {shape: {box: [0.100, 1.800, 0.300]}, pose: [-1.850, 0.000]}
  - {shape: {box: [0.100, 1.800, 0.300]}, pose: [1.716, 0.000]}
  - {shape: {box: [0.126, 0.292, 0.300]}, pose: [0.063, -0.754]}
  - {shape: {box: [0.126, 0.968, 0.300]}, pose: [0.063, 0.416]}
