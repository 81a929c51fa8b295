# sofa_test2_057: orientation test2 problem of `regrasp scenes --family sofa --set test2`. The 2-DoF twin.
# sofa seed 2000059: agent_radius=0.150 box=0.799x0.320 doorway=0.407 wall=0.103 yaw=1.296 rooms=1.734+1.699x1.734
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): at its start yaw the box spans a|sin| + b|cos| >= 0.763 m along y, more than the 0.407 m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box centre >= 0.703 m) puts it wholly past the wall
name: sofa_test2_057_2dof
bounds: [-1.952, -1.017, 1.884, 1.017]
robot: robots/disc_agent_r150.urdf
agent_start: [1.522, 0.661]
object: {name: bar, shape: {box: [0.799, 0.320, 0.100]}, start: [0.867, -0.232, -1.296], mass: 0.3}
goal: {center: [-0.853, 0.223], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [3.736, 0.100, 0.300]}, pose: [-0.034, -0.917]}
  - {shape: {box: [3.736, 0.100, 0.300]}, pose: [-0.034, 0.917]}
  - {shape: {box: [0.100, 1.734, 0.300]}, pose: [1.784, 0.000]}
  - {shape: {box: [0.100, 1.734, 0.300]}, pose: [-1.852, 0.000]}
  - {shape: {box: [0.103, 0.887, 0.300]}, pose: [-0.052, -0.424]}
  - {shape: {box: [0.103, 0.441, 0.300]}, pose: [-0.052, 0.647]}
